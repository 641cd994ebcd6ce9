/*---------------------------------------------------------------------------*\
    proppant-harness: when a parallel MP-PIC run asks to be re-split (see
    parcelLoadBalance.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "parcelLoadBalance.H"
#include "caseParameterChecks.H"
#include "proppantBalanceFile.H"
#include "volFields.H"
#include "zeroGradientFvPatchFields.H"

const char* const Foam::parcelLoadBalance::requestName = "rebalanceRequest";


Foam::parcelLoadBalance::parcelLoadBalance
(
    const fvMesh& mesh,
    const dictionary& caseParameters
)
:
    mesh_(mesh),
    threshold_(readParameter(caseParameters, "rebalanceImbalance")),
    parcelWeight_(readParameter(caseParameters, "rebalanceParcelWeight")),
    work_(0)
{
    if (Pstream::parRun())
    {
        file_ = postProcessingFile
        (
            mesh.time(),
            "parcelLoad",
            {"time", "loadImbalance", "rebalance"},
            "At each written time: loadImbalance = the busiest rank's work "
            "(cells + rebalanceParcelWeight x parcels, summed over the steps "
            "since the last written time) over the mean rank's; rebalance 1: "
            "the run stopped there to be re-split"
        );
    }
}


Foam::scalar Foam::parcelLoadBalance::imbalance() const
{
    const scalar busiest = returnReduce(work_, maxOp<scalar>());
    const scalar mean = returnReduce(work_, sumOp<scalar>())/Pstream::nProcs();
    return mean > 0 ? busiest/mean : 1;
}


void Foam::parcelLoadBalance::writeRequest
(
    const labelField& parcelsPerCell,
    scalar imbalance
) const
{
    const Time& runTime = mesh_.time();
    volScalarField load
    (
        IOobject
        (
            "parcelLoad", runTime.timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE
        ),
        mesh_,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(parcelsPerCell, celli)
    {
        load[celli] += parcelWeight_*parcelsPerCell[celli];
    }
    load.correctBoundaryConditions();
    load.write();

    if (Pstream::master())
    {
        OFstream request(runTime.globalPath()/requestName);
        request
            << "# fracturePICFoam stopped at this written time to be re-split "
            << "(Allrun removes this file when it has done so)" << nl
            << "time " << runTime.timeName() << nl
            << "loadImbalance " << imbalance << nl;
    }
    Info<< "Stopping at t = " << runTime.timeName() << " to rebalance: cell "
        << "weights in parcelLoad, request in " << requestName << nl << endl;
}


// ************************************************************************* //
