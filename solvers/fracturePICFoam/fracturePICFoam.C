/*---------------------------------------------------------------------------*\
    proppant-harness
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    fracturePICFoam

Description
    MP-PIC method for proppant in a fracture slot (Zeng & Li 2020, Section
    2.2, Eqs. 10-12 and 14), on a one-cell-thick 2D mesh of thickness w.

    Fluid (slotFluid): volume-averaged continuity and momentum with the net
    pressure (hydrostatic part of the fluid removed, as in Eq. 12), in-plane
    viscous stress, the parcels' momentum source, and the depth-averaged
    wall friction
        f_wall = 12 mu(alpha_p) / (rho_f w^2) u_f
    (Barree-Conway mu(alpha_p), libproppantModels), treated implicitly, plus
    an optional leak-off sink.

    Parcels: OpenFOAM's MPPIC cloud with the forces of
    kinematicCloudProperties (Wen-Yu drag, gravity with buoyancy, pressure
    gradient, and ours from libproppantParcels: particle stress, packing
    barrier, wall damping), rebound walls, escape through the outlet; its
    summary in the log at written times only (slotCloud.H).

    Particle fraction (particleFractionField, libproppantParcels): after the
    parcels moved and the packing projection, the volume average of the
    parcels with the cloud's averaging method (cloudInCell by default: it
    changes continuously as parcels move), registered on the mesh as
    particleFraction; the fluid, the particle stress and the packing
    barrier all read it. With averagingMethod basic it is the cloud's theta.

    Guards: the packing projection (libproppantParcels) moves parcels out of
    any cell past close packing (raw cell fraction theta) into free
    neighbours, upwards first; the particle volume fraction is capped
    (alphaP <= 1 - minFluidFraction) before it enters the fluid equations.

    Random numbers: the cloud's generator is reseeded with
    randomSeed*nProcs + processor (caseParameters randomSeed; 0 = OpenFOAM's
    default); a run that goes on from a written time mixes that time's step
    index in, so that its injections do not repeat the first run's.

    Load balance (parcelLoadBalance): on several ranks, a run whose load
    (cells and parcels) has drifted between the ranks stops at a written
    time and leaves parcelLoad and rebalanceRequest, for Allrun to re-split
    the case by that load and go on.

    The proppant balance (mass in the slot, injected, escaped through the
    escapedMass cloud function's patches, their balance) is written every
    step to postProcessing/proppantBalance/0/proppantBalance.dat.

    With `profiling { active true; }` in controlDict, <time>/uniform/profiling
    (processorN/<time>/uniform/profiling on rank N) gives the time of the
    stages cloud, projection, particleFraction, fluid and balance.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "slotCloud.H"
#include "proppantClosures.H"
#include "caseParameterChecks.H"
#include "proppantBalanceFile.H"
#include "fracturePICControls.H"
#include "slotFluid.H"
#include "slotAperture.H"
#include "packingProjection.H"
#include "particleFractionField.H"
#include "EscapedMass.H"
#include "injectionRateCheck.H"
#include "parcelLoadBalance.H"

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

    parcelLoadBalance loadBalance(mesh, caseParameters);
    auto parcelsPerCell = [&]()
    {
        labelField n(mesh.nCells(), 0);
        for (const auto& p : kinematicCloud)
        {
            ++n[p.cell()];
        }
        return n;
    };

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The parcels move in the fluid of the last step ...
        Info<< "Evolving " << kinematicCloud.name() << endl;
        {
            addProfiling(cloud, "fracturePIC::cloud");
            kinematicCloud.evolve();
        }
        {
            addProfiling(projecting, "fracturePIC::projection");
            projection.apply(kinematicCloud);
        }
        loadBalance.sample(kinematicCloud.size());
        {
            addProfiling(averaging, "fracturePIC::particleFraction");
            particleFraction.update();
        }

        // ... then the fluid (and, next step, the particle stress and the
        // packing barrier) sees where they went
        fluid.updatePhaseFraction
        (
            particleFraction(), particleFraction.thetaMax()
        );
        fluid.setParcelSource(kinematicCloud.SU(fluid.U()));
        {
            addProfiling(fluidStep, "fracturePIC::fluid");
            while (pimple.loop())
            {
                fluid.predictMomentum();
                while (pimple.correct())
                {
                    fluid.correctPressure();
                }
            }
            fluid.correctVelocity();
        }
        {
            addProfiling(balance, "fracturePIC::balance");
            #include "writeBalance.H"
        }

        runTime.write();

        // A parallel run whose parcel load drifted stops at a written time
        // for Allrun to re-split it (parcelLoadBalance.H)
        loadBalance.stopToRebalance(runTime, parcelsPerCell);

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
