/*---------------------------------------------------------------------------*\
    proppant-harness
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::slotCloud

Description
    The parcels of the slot: OpenFOAM's basicKinematicMPPICCloud, evolved
    with this class as the tracking cloud type of KinematicCloud::solve, so
    that solve's call of the cloud's info() at the end of every step reaches
    slotCloud::info.

    The stock info() sums the mass, momentum and kinetic energy of every
    parcel, takes some twenty global reductions (the cloud's, its
    injectors', its patch interaction's) and, in MPPICCloud, builds the cell
    occupancy (a list of parcel pointers per cell, rebuilt every step once
    it exists) only to print the fewest parcels per packed cell: about 9 %
    of a serial step of the paper case. The proppant balance file already
    records the parcels and the mass of every step, so slotCloud prints the
    stock summary (KinematicCloud's: parcels, mass, momentum, injection,
    each patch's parcel fates) at written times only.

    In a parallel run the stock step (MPPICCloud::motion, Cloud::move) goes
    over every parcel of the rank once more after each exchange of the
    parcels that reached a processor face, only to move the few that arrived;
    on two ranks of the paper case that traversal was 9 % of a rank's
    samples against 2 % serially. slotCloud::motion moves the arrivals alone
    in the later rounds and adds them to the cloud when they have finished
    the step, in the order the stock step leaves them in. It takes this path
    when the MPPIC corrector models (damping, packing, isotropy) are none,
    as the harness's cases have them, and the stock one otherwise.

\*---------------------------------------------------------------------------*/

#ifndef slotCloud_H
#define slotCloud_H

#include "basicKinematicMPPICCloud.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"

namespace Foam
{

class slotCloud
:
    public basicKinematicMPPICCloud
{
public:

    //- The stock MPPIC cloud's constructors
    using basicKinematicMPPICCloud::basicKinematicMPPICCloud;

    //- One step of the parcels: MPPICCloud::evolve with this type tracking
    void evolve()
    {
        if (this->solution().canEvolve())
        {
            parcelType::trackingData td(*this);
            this->solve(*this, td);
        }
    }

    //- The parcels' motion in one step (KinematicCloud::solve calls it)
    template<class TrackCloudType>
    void motion(TrackCloudType& cloud, typename parcelType::trackingData& td)
    {
        if
        (
            this->dampingModel().active()
         || this->packingModel().active()
         || this->isotropyModel().active()
        )
        {
            basicKinematicMPPICCloud::motion(cloud, td);
            return;
        }
        td.part() = parcelType::trackingData::tpLinearTrack;
        trackWithArrivals(cloud, td, this->db().time().deltaTValue());
        this->updateCellOccupancy();
    }

    //- Track every parcel through trackTime; in parallel, hand the parcels
    //  that reach a processor face to that neighbour and track only the
    //  arrivals in the following rounds, until no rank hands over any.
    template<class TrackCloudType>
    void trackWithArrivals
    (
        TrackCloudType& cloud,
        typename parcelType::trackingData& td,
        const scalar trackTime
    )
    {
        const polyBoundaryMesh& patches = this->pMesh().boundaryMesh();
        const globalMeshData& parallel = this->pMesh().globalData();
        // The ranks this one shares processor faces with, and where each
        // rank is in that list
        const labelList& nbrRanks = parallel[Pstream::myProcNo()];
        labelList nbrIndex(Pstream::nProcs(), -1);
        forAll(nbrRanks, i)
        {
            nbrIndex[nbrRanks[i]] = i;
        }

        for (parcelType& p : *this)
        {
            p.stepFraction() = 0;
        }

        // Per neighbour: the parcels handed over, and for each the index
        // (in globalMeshData's processorPatches) of the neighbour's side
        List<IDLList<parcelType>> handOver(nbrRanks.size());
        List<DynamicList<label>> handOverPatch(nbrRanks.size());

        // Track the parcels of `parcels` (this cloud, or parcels that just
        // arrived, which join it once they have finished the step)
        auto track = [&](IDLList<parcelType>& parcels, const bool arrived)
        {
            for (parcelType& p : parcels)
            {
                if (!p.move(cloud, td, trackTime))
                {
                    delete parcels.remove(&p);
                }
                else if (td.switchProcessor)
                {
                    const label patchi = p.patch();
                    const label i = nbrIndex
                    [
                        refCast<const processorPolyPatch>(patches[patchi])
                       .neighbProcNo()
                    ];
                    p.prepareForParallelTransfer();
                    handOver[i].append(parcels.remove(&p));
                    handOverPatch[i].append
                    (
                        parallel.processorPatchNeighbours()[patchi]
                    );
                }
                else if (arrived)
                {
                    this->addParticle(parcels.remove(&p));
                }
            }
        };

        track(*this, false);

        while (Pstream::parRun())
        {
            PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
            forAll(handOver, i)
            {
                if (handOver[i].size())
                {
                    UOPstream toNbr(nbrRanks[i], buffers);
                    toNbr << handOverPatch[i] << handOver[i];
                }
                handOver[i].clear();
                handOverPatch[i].clear();
            }
            labelList bytesFrom(Pstream::nProcs());
            buffers.finishedSends(bytesFrom);

            bool received = false;
            for (const label n : bytesFrom)
            {
                received = received || n > 0;
            }
            if (!returnReduce(received, orOp<bool>()))
            {
                break;
            }

            IDLList<parcelType> arrivals;
            for (const label rank : nbrRanks)
            {
                if (!bytesFrom[rank])
                {
                    continue;
                }
                UIPstream fromNbr(rank, buffers);
                const labelList patchIndex(fromNbr);
                IDLList<parcelType> incoming
                (
                    fromNbr, typename parcelType::iNew(this->pMesh())
                );
                label k = 0;
                for (parcelType& p : incoming)
                {
                    p.correctAfterParallelTransfer
                    (
                        parallel.processorPatches()[patchIndex[k++]], td
                    );
                    arrivals.append(incoming.remove(&p));
                }
            }
            track(arrivals, true);
        }
    }

    //- The cloud's summary, at written times
    void info()
    {
        if (this->db().time().writeTime())
        {
            cloudType::info();
        }
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
