// proppant-harness, concentrationTransportFoam: the total of the proppant classes.
// SPDX-License-Identifier: GPL-3.0-or-later

// C = sum of the classes' cells; its boundary values from its own conditions
// (the total's inflow, zero gradient at the walls).
{
    scalarField& Ci = C.primitiveFieldRef();
    Ci = classC[0].primitiveField();
    for (label i = 1; i < classC.size(); ++i)
    {
        Ci += classC[i].primitiveField();
    }
    C.correctBoundaryConditions();
}
