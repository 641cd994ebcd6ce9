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

\*---------------------------------------------------------------------------*/

#ifndef slotCloud_H
#define slotCloud_H

#include "basicKinematicMPPICCloud.H"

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
