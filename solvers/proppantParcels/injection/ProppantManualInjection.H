/*---------------------------------------------------------------------------*\
    proppant-harness: OpenFOAM's manualInjection with a proppant class's
    particle density.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::ProppantManualInjection

Description
    manualInjection (parcels at the positions of a file, one diameter from
    its sizeDistribution) whose parcels take the density of its rhoParticle
    entry (parcelDensity): the initial parcels of one proppant class.
    Everything else is manualInjection's.

Usage (kinematicCloudProperties, injectionModels)
    initial0fine
    {
        type            proppantManualInjection;
        rhoParticle     2650;
        positionsFile   "kinematicCloudPositions0";
        ... manualInjection's entries
    }

SourceFiles
    ProppantManualInjection.C

\*---------------------------------------------------------------------------*/

#ifndef ProppantManualInjection_H
#define ProppantManualInjection_H

#include "ManualInjection.H"
#include "parcelDensity.H"

namespace Foam
{

template<class CloudType>
class ProppantManualInjection
:
    public ManualInjection<CloudType>
{
    const parcelDensity density_;

public:

    TypeName("proppantManualInjection");

    ProppantManualInjection
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    )
    :
        ManualInjection<CloudType>(dict, owner, modelName),
        density_(this->coeffDict())
    {}

    ProppantManualInjection(const ProppantManualInjection<CloudType>& im)
    :
        ManualInjection<CloudType>(im),
        density_(im.density_)
    {}

    virtual autoPtr<InjectionModel<CloudType>> clone() const
    {
        return autoPtr<InjectionModel<CloudType>>
        (
            new ProppantManualInjection<CloudType>(*this)
        );
    }

    virtual ~ProppantManualInjection() = default;

    //- manualInjection's diameter and velocity, then the density
    virtual void setProperties
    (
        const label parcelI,
        const label nParcels,
        const scalar time,
        typename CloudType::parcelType& parcel
    )
    {
        ManualInjection<CloudType>::setProperties
        (
            parcelI, nParcels, time, parcel
        );
        density_.apply(parcel);
    }
};

} // End namespace Foam

#endif
