/*---------------------------------------------------------------------------*\
    proppant-harness: when a parallel MP-PIC run asks to be re-split.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::parcelLoadBalance

Description
    The work of each MPI rank, cells + rebalanceParcelWeight x parcels, summed
    over the steps between two written times. At each written time before the
    end, the busiest rank's work over the mean rank's is the load imbalance of
    that interval: logged, and a row of
    postProcessing/parcelLoad/<startTime>/parcelLoad.dat (time, loadImbalance,
    rebalance). Above rebalanceImbalance the run stops there (endTime set to
    now: the time is already written), after writing each cell's weight,
    parcelLoad = 1 + rebalanceParcelWeight x its parcels, and the file
    rebalanceRequest in the case folder. Allrun then reconstructs, decomposes
    again with weightField parcelLoad (system/rebalanceParDict) and goes on
    from that time.

    OpenFOAM v1912 cannot move parcels between ranks inside a run (its
    redistribution is a separate application), so the re-split happens
    between two runs. A serial run never stops here.

SourceFiles
    parcelLoadBalance.C

\*---------------------------------------------------------------------------*/

#ifndef parcelLoadBalance_H
#define parcelLoadBalance_H

#include "fvMesh.H"
#include "OFstream.H"
#include "labelField.H"

namespace Foam
{

class parcelLoadBalance
{
    const fvMesh& mesh_;

    //- Stop above this imbalance (rebalanceImbalance)
    const scalar threshold_;

    //- Cost of a parcel against a cell (rebalanceParcelWeight)
    const scalar parcelWeight_;

    //- This rank's work since the last written time
    scalar work_;

    //- The master's parcelLoad.dat (parallel runs only)
    autoPtr<OFstream> file_;

    //- Write parcelLoad and rebalanceRequest
    void writeRequest(const labelField& parcelsPerCell, scalar imbalance) const;

public:

    //- Name of the request file in the case folder (Allrun tests for it)
    static const char* const requestName;

    parcelLoadBalance(const fvMesh& mesh, const dictionary& caseParameters);

    //- Add this step's work: the rank's cells and its parcels
    void sample(label nParcels)
    {
        work_ += mesh_.nCells() + parcelWeight_*nParcels;
    }

    //- After runTime.write(): at a written time before the end, the interval's
    //  imbalance; true (and the run told to stop now) when it is above the
    //  threshold. parcelsPerCell is called only then; it gives this rank's
    //  parcels in each of its cells.
    template<class CountParcels>
    bool stopToRebalance(Time& runTime, const CountParcels& parcelsPerCell);

    //- The interval's imbalance, with one reduction over the ranks
    scalar imbalance() const;
};


// * * * * * * * * * * * * * * * Member Templates  * * * * * * * * * * * * * //

template<class CountParcels>
bool parcelLoadBalance::stopToRebalance
(
    Time& runTime,
    const CountParcels& parcelsPerCell
)
{
    // Nothing is left to gain at the last written time
    const bool last =
        runTime.value() + 0.5*runTime.deltaTValue() >= runTime.endTime().value();
    if (!Pstream::parRun() || !runTime.writeTime() || last)
    {
        return false;
    }
    const scalar ratio = imbalance();
    work_ = 0;
    const bool stop = ratio > threshold_;
    Info<< "Load imbalance since the last write: " << ratio
        << " (busiest rank / mean; rebalance above " << threshold_ << ")"
        << endl;
    if (file_.valid())
    {
        file_() << runTime.value() << ' ' << ratio << ' ' << label(stop)
            << endl;
    }
    if (stop)
    {
        writeRequest(parcelsPerCell(), ratio);
        runTime.setEndTime(runTime.value());
    }
    return stop;
}

} // End namespace Foam

#endif

// ************************************************************************* //
