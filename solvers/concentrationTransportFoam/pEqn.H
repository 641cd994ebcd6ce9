// proppant-harness, concentrationTransportFoam: the pressure equation.
// SPDX-License-Identifier: GPL-3.0-or-later

// Pressure Poisson equation (Eq. 9) for the slurry flux, buoyancy on faces:
//     div(phiS) = -w leakOffRate,
//     phiS = -M |Sf| snGrad(p_rgh) + phig,  phig = -M |Sf| g.x_f snGrad(rho).
{
    addProfiling(pEqn, "concentrationTransport::pEqn");
    // Start from the solved pressures of the last steps, extrapolated.
    {
        const List<scalarField>& h = p_rghHistory;
        const label order =
            min(p_rghHistorySize - 1, controls.pressureExtrapolationOrder());
        scalarField& pI = p_rgh.primitiveFieldRef();
        if (order == 1)
        {
            pI = 2*h[0] - h[1];
        }
        else if (order == 2)
        {
            pI = 3*h[0] - 3*h[1] + h[2];
        }
    }

    // Mobility w^3/(12 mu phi): phi, the wall friction over the cubic law's,
    // at the gap Reynolds number rho |Us| w / mu of the last step's flux
    // (wallFrictionLaw; 1 for the laminar law)
    tmp<volScalarField> tfriction(mu);
    if (closures.flowDependentFriction())
    {
        const volScalarField speed
        (
            mag(fvc::reconstruct(phiS))/apertureRatio
        );
        tfriction = mu*closures.frictionRatio(rho*speed*aperture/mu);
    }
    const surfaceScalarField Mf
    (
        "mobility", apertureMobility/fvc::interpolate(tfriction())
    );

    const surfaceScalarField phig
    (
        "phig", -Mf*ghf*fvc::snGrad(rho)*mesh.magSf()
    );

    // Inlet and walls (fixedFluxPressure): the p_rgh gradient that carries
    // the flux prescribed by the Us boundary condition.
    tmp<FieldField<fvsPatchField, scalar>> tsnGradB
    (
        phig.boundaryField()/(mesh.magSf().boundaryField()*Mf.boundaryField())
    );
    FieldField<fvsPatchField, scalar>& snGradB = tsnGradB.ref();
    forAll(snGradB, patchi)
    {
        const scalarField phiB
        (
            (Us.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi])
           *apertureRatioF.boundaryField()[patchi]
        );
        snGradB[patchi] -=
            phiB
           /(mesh.magSf().boundaryField()[patchi]*Mf.boundaryField()[patchi]);
    }
    setSnGrad<fixedFluxPressureFvPatchScalarField>
    (
        p_rgh.boundaryFieldRef(), snGradB
    );

    fvScalarMatrix pEqn
    (
        fvm::laplacian(Mf, p_rgh)
     ==
        fvc::div(phig)
      + dimensionedScalar("leakOffRate", dimless/dimTime, controls.leakOffRate())
       *apertureRatio
    );
    pEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));
    // One solve to the tighter of maxFinalResidual and relTol (p_rgh) times
    // the last step's initial residual (the start error changes slowly from
    // step to step), never below p_rgh's own tolerance: the relative part
    // keeps a fluid at rest at rest, the absolute floor matters where a small
    // error drives a flow comparable with the settling (near-static states).
    // A poor start (initial fields, a sudden change) continues to p_rghFinal.
    dictionary solverControls(mesh.solver(p_rgh.select(false)));
    const scalar floorTolerance = solverControls.get<scalar>("tolerance");
    const scalar reduction = solverControls.get<scalar>("relTol");
    solverControls.set
    (
        "tolerance",
        max
        (
            min(controls.maxFinalResidual(), reduction*p_rghLastInitialResidual),
            floorTolerance
        )
    );
    solverControls.set("relTol", 0);
    // Near rest (a settled bed, the sub-steps of buoyancySubSteps.H) the
    // target can lie below the round-off floor of the solve, and GAMG would
    // cycle to its 1000 iterations without gaining a digit. A solve that does
    // not converge in 100 cycles (2-3 are usual) has found that floor; twice
    // it is the target from then on.
    solverControls.set
    (
        "tolerance",
        max
        (
            solverControls.get<scalar>("tolerance"),
            min(2*p_rghRoundOff, controls.maxFinalResidual())
        )
    );
    if (!solverControls.found("maxIter"))
    {
        solverControls.set("maxIter", 100);
    }
    addProfiling(pEqnSolve, "concentrationTransport::pEqn::solve");
    const SolverPerformance<scalar> sp(pEqn.solve(solverControls));
    p_rghLastInitialResidual = sp.initialResidual();
    if (!sp.converged())
    {
        p_rghRoundOff = max(p_rghRoundOff, sp.finalResidual());
    }
    if (sp.initialResidual() > controls.fullSolveAboveResidual())
    {
        pEqn.solve(mesh.solver(p_rgh.select(true)));
    }
    endProfiling(pEqnSolve);

    phiS = phig - pEqn.flux();

    for (label i = p_rghHistory.size() - 1; i > 0; --i)
    {
        p_rghHistory[i].transfer(p_rghHistory[i - 1]);
    }
    p_rghHistory[0] = p_rgh.primitiveField();
    p_rghHistorySize = min(p_rghHistorySize + 1, p_rghHistory.size());
}
