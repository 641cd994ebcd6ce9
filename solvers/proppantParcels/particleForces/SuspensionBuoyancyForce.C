/*---------------------------------------------------------------------------*\
    proppant-harness: particle force suspensionBuoyancy (see
    SuspensionBuoyancyForce.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SuspensionBuoyancyForce.H"
#include "particleFractionLookup.H"

template<class CloudType>
Foam::SuspensionBuoyancyForce<CloudType>::SuspensionBuoyancyForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
    fractionName_
    (
        this->coeffs().template getOrDefault<word>("fraction", "particleFraction")
    ),
    meanDensity_(mesh.nCells(), 0),
    fraction_(nullptr)
{}


template<class CloudType>
Foam::SuspensionBuoyancyForce<CloudType>::SuspensionBuoyancyForce
(
    const SuspensionBuoyancyForce& sb
)
:
    ParticleForce<CloudType>(sb),
    fractionName_(sb.fractionName_),
    meanDensity_(sb.meanDensity_),
    fraction_(sb.fraction_)
{}


template<class CloudType>
void Foam::SuspensionBuoyancyForce<CloudType>::cacheFields(const bool store)
{
    if (!store)
    {
        return;
    }
    fraction_ = &lookupParticleFraction(this->mesh(), fractionName_, typeName);
    scalarField mass(meanDensity_.size(), 0);
    scalarField volume(meanDensity_.size(), 0);
    for (const auto& p : this->owner())
    {
        mass[p.cell()] += p.nParticle()*p.mass();
        volume[p.cell()] += p.nParticle()*p.volume();
    }
    forAll(meanDensity_, celli)
    {
        meanDensity_[celli] =
            volume[celli] > 0 ? mass[celli]/volume[celli] : 0;
    }
}


template<class CloudType>
Foam::forceSuSp Foam::SuspensionBuoyancyForce<CloudType>::calcNonCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    forceSuSp value(Zero);
    const scalar rhoMean = meanDensity_[p.cell()];
    if (rhoMean > 0 && p.rho() != rhoMean)
    {
        const scalar alphaP = (*fraction_)[p.cell()];
        value.Su() =
            mass*this->owner().g().value()
           *alphaP*(p.rho() - rhoMean)/(p.rho()*max(1 - alphaP, SMALL));
    }
    return value;
}


// ************************************************************************* //
