/*---------------------------------------------------------------------------*\
    proppant-harness

Application
    fracturePICFoam

Description
    MP-PIC method for proppant in a fracture slot (Zeng & Li 2020, Section
    2.2, Eqs. 10-12 and 14), on a one-cell-thick 2D mesh of thickness w.

    Fluid: volume-averaged continuity and momentum with the net pressure
    (hydrostatic part of the fluid removed, as in Eq. 12), in-plane viscous
    stress, the parcels' momentum source, and the depth-averaged wall friction
        f_wall = 12 mu(alpha_p) / (rho_f w^2) u_f
    (Barree-Conway mu(alpha_p), closure library), treated implicitly, plus an
    optional leak-off sink.

    Parcels: OpenFOAM's MPPIC cloud with the forces of kinematicCloudProperties
    (Wen-Yu drag, gravity with buoyancy, pressure gradient, our wall damping),
    implicit packing with the Harris-Crighton particle stress, rebound walls,
    escape through the outlet.

    Guards: a packing projection moves parcels out of any cell past close
    packing into free neighbours, upwards first (packingProjection.H); the
    particle volume fraction is capped (alphaP <= 1 - minFluidFraction)
    before it enters the fluid equations, and the proppant
    balance (mass in the slot, injected, escaped) is written every step to
    postProcessing/proppantBalance/0/proppantBalance.dat.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "proppantBalanceFile.H"
#include "basicKinematicMPPICCloud.H"
#include "proppantClosures.H"
#include "caseParameterChecks.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "MP-PIC method for proppant in a fracture slot (Zeng & Li 2020)"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    #include "createFields.H"
    #include "createBalance.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        Info<< "Evolving " << kinematicCloud.name() << endl;
        kinematicCloud.evolve();

        #include "packingProjection.H"

        #include "updatePhaseFraction.H"

        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        // Cell velocity consistent with the face fluxes. At a fixed-velocity
        // inlet the pressure-gradient flux through the inlet face is zero, so
        // the momentum-equation cell velocity there sees half the friction
        // gradient (0.13 instead of 0.2 m/s in a clear slot at 100 cP) and
        // would brake the injected parcels.
        U = fvc::reconstruct(phi);
        U.correctBoundaryConditions();

        #include "writeBalance.H"

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
