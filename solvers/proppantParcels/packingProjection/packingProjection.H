/*---------------------------------------------------------------------------*\
    proppant-harness: the packing projection of fracturePICFoam's parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::packingProjection

Description
    After the parcels moved, no cell stays past close packing.

    Why: sand cannot pack past alphaPacked; in a real bank the contacts stop
    the grains and the excess stays in the free space above or beside. The
    particle stress and the packing barrier only act on velocities,
    explicitly, one step late: in the dense bottom rows of a bank the
    settling current, the drag and the parcel discreteness still filled
    cells to 1.06-1.48 (paper case, Re 1000). This step enforces the
    constraint on positions instead, as the packing "projection" of MP-PIC
    and the particle shifting of coarse-grained DEM do.

    Every cell above alphaPacked + tolerance (a donor) hands whole parcels,
    the ones nearest the receiving face, across one face into a neighbour,
    until it is at alphaPacked. The receiver is, in this order: the cell
    above (against gravity) with free space, the side neighbour with most
    free space, the cell below with free space, or, when no neighbour has
    room, the cell above anyway (it passes the excess on upwards in the next
    sweep, so a packed column lifts its excess to its top). Sweeps repeat
    until no donor is left or maxSweeps is reached.

    Parcels are moved, never changed: the mass is kept exactly. A moved
    parcel keeps its velocity except for any component back into the cell
    it left (an inelastic contact with the packed cell). The fraction is
    the cloud's own cell fraction sum(nParticle V_p)/V_cell, the one the
    balance file reports.

    In parallel a processor face is a face like any other: the room across
    it is the neighbour rank's cell fraction at the start of the sweep (less
    what this rank sent it since), and a parcel handed across it travels
    to that rank at the end of the sweep through the cloud's own transfer
    protocol, then goes as far into its new cell as it was from the face.
    Cyclic faces are not used.

Usage (kinematicCloudProperties; the values come from caseParameters)
    packingProjection
    {
        active      $packingProjection;
        alphaPacked $closePacking;
        tolerance   $packingProjectionTolerance;
        maxSweeps   $packingProjectionMaxSweeps;
    }
    Without the subdictionary, or with active off, it does nothing.

SourceFiles
    packingProjection.C

\*---------------------------------------------------------------------------*/

#ifndef packingProjection_H
#define packingProjection_H

#include "fvMesh.H"
#include "DynamicList.H"
#include "Switch.H"
#include "IDLList.H"

namespace Foam
{

template<class CloudType>
class packingProjection
{
    typedef typename CloudType::parcelType parcelType;

    Switch active_;
    scalar alphaPacked_;
    scalar tolerance_;
    label maxSweeps_;

    //- Unit vector against gravity
    vector up_;

    //- Parcels on their way to the neighbour ranks in this sweep (indexed as
    //  the mesh's neighbour processors): the parcels, the receiving patch
    //  (as the neighbour numbers its processor patches) and the distance
    //  each goes into its new cell
    struct outbox
    {
        List<IDLList<parcelType>> parcels;
        List<DynamicList<label>> patches;
        List<DynamicList<scalar>> distances;
        labelList slotOfProc;

        explicit outbox(const polyMesh& mesh);
    };


    // Private Member Functions

        //- The face of celli to hand a parcel across (-1: none), by the
        //  order of preference above; volP the particle volume per cell,
        //  nbrTheta the particle fraction across each processor face
        label receivingFace
        (
            const fvMesh& mesh,
            const label celli,
            const scalarField& volP,
            const scalarField& nbrTheta
        ) const;

        //- Move the parcel of celli nearest to facei across it; the
        //  bookkeeping of the parcel lists and cell volumes follows it (a
        //  parcel on a processor face goes into the outbox). False when the
        //  parcel is still in celli.
        bool handOver
        (
            CloudType& cloud,
            const label celli,
            const label facei,
            List<DynamicList<parcelType*>>& cellParcels,
            scalarField& volP,
            scalarField& nbrTheta,
            const scalarField& nbrV,
            outbox& out
        ) const;

        //- Send the outbox to the neighbour ranks and take in what they
        //  sent (collective); returns the parcels received
        label exchange
        (
            CloudType& cloud,
            outbox& out,
            List<DynamicList<parcelType*>>& cellParcels,
            scalarField& volP
        ) const;


public:

    //- From the packingProjection subdictionary of kinematicCloudProperties
    //  and gravity (whose direction only is used)
    packingProjection(const dictionary& dict, const vector& g);

    bool active() const { return active_; }

    //- Bring every cell of the cloud past alphaPacked + tolerance back to
    //  alphaPacked; logs what it did. Returns the number of parcels moved
    //  (all processors).
    label apply(CloudType& cloud) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "packingProjection.C"
#endif

#endif
