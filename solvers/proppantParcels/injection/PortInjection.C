/*---------------------------------------------------------------------------*\
    proppant-harness: injection model portInjection (see PortInjection.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PortInjection.H"
#include "distributionModel.H"
#include "mathematicalConstants.H"

template<class CloudType>
Foam::scalar Foam::PortInjection<CloudType>::proppantFlow(const scalar t) const
{
    const scalar time = t + this->SOI_;
    return max(flowRate_.value(time), 0)*max(concentration_.value(time), 0);
}


template<class CloudType>
Foam::scalar Foam::PortInjection<CloudType>::proppantVolume
(
    const scalar t0,
    const scalar t1,
    const label n
) const
{
    // Simpson's rule on n sub-intervals: exact on a schedule's constant and
    // linear pieces, and within a step of a table's corners
    const scalar h = (t1 - t0)/n;
    scalar volume = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar a = t0 + i*h;
        volume +=
            h/6*(proppantFlow(a) + 4*proppantFlow(a + h/2) + proppantFlow(a + h));
    }
    return volume;
}


template<class CloudType>
void Foam::PortInjection<CloudType>::setGeometry()
{
    const polyPatch& pp = this->owner().mesh().boundaryMesh()[this->patchId_];
    const scalar area = gSum(pp.magFaceAreas());
    if (area <= 0)
    {
        FatalErrorInFunction
            << "portInjection " << this->modelName() << ": patch "
            << pp.name() << " has no faces" << exit(FatalError);
    }
    inwardPerArea_ = -gSum(vectorField(pp.faceAreas()))/sqr(area);
}


template<class CloudType>
Foam::PortInjection<CloudType>::PortInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    PatchInjection<CloudType>(dict, owner, modelName),
    flowRate_(owner.db().time(), "flowRate", this->coeffDict()),
    concentration_(owner.db().time(), "concentration", this->coeffDict()),
    parcelVolume_(0),
    density_(this->coeffDict()),
    inwardPerArea_(Zero),
    volumeDue_(0),
    integratedTo_(0),
    parcelsGiven_(-1)
{
    if (this->parcelBasis_ != InjectionModel<CloudType>::pbFixed)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "portInjection " << modelName
            << " needs parcelBasisType fixed (its parcel count follows the "
            << "proppant flow)" << exit(FatalIOError);
    }
    const dictionary& sizeDict = this->coeffDict().subDict("sizeDistribution");
    if (sizeDict.get<word>("type") != "fixedValue")
    {
        FatalIOErrorInFunction(sizeDict)
            << "portInjection " << modelName
            << " needs a fixedValue sizeDistribution (one grain size)"
            << exit(FatalIOError);
    }
    const scalar d =
        distributionModel::New(sizeDict, owner.rndGen())->meanValue();
    parcelVolume_ =
        this->nParticleFixed_*constant::mathematical::pi/6*pow3(d);
    if (parcelVolume_ <= 0)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "portInjection " << modelName << ": nParticle and the grain "
            << "size must be > 0" << exit(FatalIOError);
    }
    setGeometry();

    // The whole schedule's proppant, for the volume fractions of the base
    // class
    this->volumeTotal_ =
        max(proppantVolume(0, this->timeEnd() - this->SOI_, 10000), VSMALL);
}


template<class CloudType>
Foam::PortInjection<CloudType>::PortInjection
(
    const PortInjection<CloudType>& im
)
:
    PatchInjection<CloudType>(im),
    flowRate_(im.flowRate_),
    concentration_(im.concentration_),
    parcelVolume_(im.parcelVolume_),
    density_(im.density_),
    inwardPerArea_(im.inwardPerArea_),
    volumeDue_(im.volumeDue_),
    integratedTo_(im.integratedTo_),
    parcelsGiven_(im.parcelsGiven_)
{}


template<class CloudType>
void Foam::PortInjection<CloudType>::updateMesh()
{
    PatchInjection<CloudType>::updateMesh();
    setGeometry();
}


template<class CloudType>
Foam::label Foam::PortInjection<CloudType>::parcelsToInject
(
    const scalar time0,
    const scalar time1
)
{
    const scalar duration = this->timeEnd() - this->SOI_;
    if (parcelsGiven_ < 0)
    {
        // A run (re)started at time0: what was due before it was given
        integratedTo_ = min(max(time0, 0), duration);
        volumeDue_ = proppantVolume(0, integratedTo_, 10000);
        parcelsGiven_ = floor(volumeDue_/parcelVolume_ + 0.5);
    }
    // The base class holds time0 while a step's share is below one parcel:
    // integrate only what is new
    const scalar t1 = min(time1, duration);
    if (t1 > integratedTo_)
    {
        volumeDue_ += proppantVolume(integratedTo_, t1, 4);
        integratedTo_ = t1;
    }
    // Rounded to the nearest parcel: the injected proppant stays within half
    // a parcel of the schedule's
    const label due = floor(volumeDue_/parcelVolume_ + 0.5);
    const label n = max(due - parcelsGiven_, 0);
    parcelsGiven_ += n;
    return n;
}


template<class CloudType>
Foam::scalar Foam::PortInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    const scalar duration = this->timeEnd() - this->SOI_;
    const scalar t0 = min(max(time0, 0), duration);
    const scalar t1 = min(time1, duration);
    return t1 > t0 ? proppantVolume(t0, t1, 4) : 0;
}


template<class CloudType>
void Foam::PortInjection<CloudType>::setProperties
(
    const label parcelI,
    const label nParcels,
    const scalar time,
    typename CloudType::parcelType& parcel
)
{
    PatchInjection<CloudType>::setProperties(parcelI, nParcels, time, parcel);
    const scalar now = this->owner().db().time().value();
    parcel.U() = inwardPerArea_*max(flowRate_.value(now), 0);
    density_.apply(parcel);
}


// ************************************************************************* //
