/*---------------------------------------------------------------------------*\
    proppant-harness: the particle density an injection gives its parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::parcelDensity

Description
    With several proppant classes one cloud carries them all (one particle
    fraction, one packing, one particle stress for the mixture), each parcel
    with its own diameter and density: KinematicParcel keeps both per parcel,
    and drag, gravity and buoyancy read them from the parcel. The cloud sets
    a new parcel's density to its rho0 before the injection model's
    setProperties; an injection with a rhoParticle entry (its class's,
    checked against the registry's range) sets it there instead.

\*---------------------------------------------------------------------------*/

#ifndef parcelDensity_H
#define parcelDensity_H

#include "dictionary.H"
#include "caseParameterChecks.H"

namespace Foam
{

class parcelDensity
{
    //- The parcels' density [kg/m^3]; <= 0: the cloud's rho0
    scalar rho_;

public:

    //- From an injection model's coefficients (optional rhoParticle)
    explicit parcelDensity(const dictionary& coeffs)
    :
        rho_
        (
            coeffs.found("rhoParticle")
          ? readParameter(coeffs, "rhoParticle")
          : -1
        )
    {}

    //- Give a new parcel the density, if one was given
    template<class ParcelType>
    void apply(ParcelType& parcel) const
    {
        if (rho_ > 0)
        {
            parcel.rho() = rho_;
        }
    }
};

} // End namespace Foam

#endif
