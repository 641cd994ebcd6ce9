/*---------------------------------------------------------------------------*\
    proppant-harness: particle force of fracturePICFoam's parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::SuspensionBuoyancyForce

Description
    The buoyancy of a suspension of several particle densities (proppant
    classes). A parcel's gravity force counts the fluid's buoyancy,
    m g (1 - rho_f/rho_p), and the drag's alpha_f^-3.65 turns it into the
    suspension's for a single density (see proppantClosures.H). With several
    densities the suspension's buoyancy on class i is
    m g (rho_i - rho_s)/(rho_i alpha_f), rho_s = rho_f alpha_f + sum_j rho_j
    alpha_j (the multi-class closure of the concentration method,
    multiClassSettling.H); the difference is this force,

        F = m g alpha_p (rho_p - rho_pMean)/(rho_p alpha_f),

    alpha_p the particle fraction the other forces read (coefficient
    `fraction`, default particleFraction), rho_pMean the cell's mean particle
    density (particle mass over particle volume of its parcels). It is zero
    for a single density and sums to zero over the parcels of a cell: the
    other classes' weight carried by the pressure, passed between the
    classes, not to the fluid (a non-coupled force).

Usage (kinematicCloudProperties, subModels.particleForces)
    suspensionBuoyancy {}

SourceFiles
    SuspensionBuoyancyForce.C

\*---------------------------------------------------------------------------*/

#ifndef SuspensionBuoyancyForce_H
#define SuspensionBuoyancyForce_H

#include "ParticleForce.H"

namespace Foam
{

template<class CloudType>
class SuspensionBuoyancyForce
:
    public ParticleForce<CloudType>
{
    //- Name of the particle fraction field on the mesh
    const word fractionName_;

    //- Per cell: the mean particle density of its parcels [kg/m3] (0: none)
    scalarField meanDensity_;

    //- The particle fraction field, looked up once per step (cacheFields)
    const volScalarField* fraction_;

public:

    TypeName("suspensionBuoyancy");

    SuspensionBuoyancyForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    );

    SuspensionBuoyancyForce(const SuspensionBuoyancyForce& sb);

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new SuspensionBuoyancyForce<CloudType>(*this)
        );
    }

    virtual ~SuspensionBuoyancyForce() = default;

    //- The cells' mean particle density, from the parcels now in them,
    //  and the particle fraction field
    virtual void cacheFields(const bool store);

    virtual forceSuSp calcNonCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc
    ) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "SuspensionBuoyancyForce.C"
#endif

#endif
