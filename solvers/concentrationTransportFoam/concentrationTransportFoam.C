/*---------------------------------------------------------------------------*\
    proppant-harness
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    concentrationTransportFoam

Description
    Concentration transport approach for proppant in a fracture slot
    (Zeng & Li 2020, Section 2.1, Eq. 13), on a one-cell-thick 2D mesh whose
    thickness is the fracture aperture (x along the slot, y up).

    Per time step:
      1. slurry viscosity mu(C) (Barree-Conway) and density
         rho_s = rho_f (1 - C) + rho_p C; face mobility M = w^3/(12 mu);
      2. pressure (Eq. 9), buoyancy on faces as in OpenFOAM's buoyant
         solvers: p = p_rgh + rho_s g.x, and
             phiS = -M |Sf| (snGrad(p_rgh) + g.x_f snGrad(rho_s)),
             div(phiS) = -w leakOffRate,
         so that a stratified slurry at rest stays at rest;
      3. concentration (Eq. 2) with particle flux = C phiS (convection
         scheme from fvSchemes, div(phiS,C)) plus the Godunov face flux of
         the Kynch settling flux C (1 - C) v(C) (kynchSettlingFlux), advanced
         by an SSP Runge-Kutta scheme (RK3, SSPRK43; or forward Euler for TVD
         schemes), sub-cycled to keep each stage's Courant number below
         maxCourant.
         The default scheme is WENO5 (library proppantModels, convection/)
         with the global-bounds flux limiter (boundedFluxLimiter).

    With proppant classes (caseParameters' proppantClasses) step 3 advances
    one field per class, C.<class>, with each class's hindered settling in
    the mixture (multiClassSettling), and C is their total; the slurry
    density is rho_f (1 - C) + sum_i rho_i C_i.
    flowModel prescribed (verification) skips step 2: phiS stays the flux
    of the initial Us field.

    All parameters come from constant/caseParameters. The proppant balance
    (inventory, cumulative in and out, particle volume in m3) is written to
    postProcessing/proppantBalance/0/proppantBalance.dat.

    With `profiling { active true; }` in controlDict, <time>/uniform/profiling
    gives the time of the stages buoyancyRate (the sub-step check), pEqn (and
    of it solve, the linear solver), CEqn, properties and balance (the
    balance file's row), and of CEqn's parts in all its Runge-Kutta stages:
    flux (the scheme's and upwind's face fluxes), settling, limiter and
    residual.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "proppantBalanceFile.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "proppantClosures.H"
#include "caseParameterChecks.H"
#include "concentrationControls.H"
#include "kynchSettlingFlux.H"
#include "multiClassSettling.H"
#include "convectiveFluxes.H"
#include "boundedFluxLimiter.H"
#include "slotAperture.H"
#include "processorFvPatch.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Concentration transport approach for proppant in a fracture slot"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "createBalance.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        // The inlets' flow and concentration at the new time (a schedule's
        // Function1s): the pressure equation's flux conditions read Us's
        // boundary values, the concentration fluxes C's.
        Us.correctBoundaryConditions();
        forAll(transported, i)
        {
            transported[i].correctBoundaryConditions();
        }
        C.correctBoundaryConditions();
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "buoyancySubSteps.H"
        for (label part = 0; part < nBuoyancy; ++part)
        {
            if (!controls.prescribedFlow())
            {
                #include "pEqn.H"
            }
            #include "CEqn.H"
            addProfiling(properties, "concentrationTransport::properties");
            #include "updateProperties.H"
        }
        if (nBuoyancy > 1)
        {
            Info<< "Buoyancy exchange rate " << buoyancyRate << " 1/s: "
                << nBuoyancy << " pressure-concentration sub-steps" << nl;
        }
        #include "writeBalance.H"

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
