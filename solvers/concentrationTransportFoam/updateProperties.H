// proppant-harness, concentrationTransportFoam: slurry properties after the concentration update.
// SPDX-License-Identifier: GPL-3.0-or-later

// Slurry properties at the new concentration, and the output velocities.
rho = rhoF*(1 - C) + rhoP*C;
#include "slurryDensity.H"
if (controls.slurryViscosity())
{
    mu = closures.viscosity(C);
}

// Output-only fields, at write times.
if (runTime.writeTime())
{
    p = p_rgh + rho*gh;

    // Cell slurry velocity, from the aperture-weighted face flux.
    Us = fvc::reconstruct(phiS)/apertureRatio;
    Us.correctBoundaryConditions();

    // u_p = u_s + (1 - C) v(C) g/|g| (Eq. 5 with u_s = u_f + C v g/|g|)
    // (classes: the proppant-volume mean of the classes' settling)
    const volScalarField vs
    (
        classSettling
      ? classSettling->meanSettlingSpeed(transported)
      : (1 - C)*closures.settlingSpeed(C)
    );
    Up = Us + (controls.settling() ? vs*gHat : 0*vs*gHat);
}
