/*---------------------------------------------------------------------------*\
    proppant-harness: particle force wallDamping (see WallDampingForce.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallDampingForce.H"

template<class CloudType>
Foam::WallDampingForce<CloudType>::WallDampingForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    rate_(this->coeffs().template get<scalar>("dampingRate"))
{
    if (rate_ < 0)
    {
        FatalIOErrorInFunction(this->coeffs())
            << "dampingRate = " << rate_ << " must be >= 0 (1/tauW, 1/s)"
            << exit(FatalIOError);
    }
    Info<< "    wall damping rate 1/tauW = " << rate_ << " 1/s" << endl;
}


template<class CloudType>
Foam::WallDampingForce<CloudType>::WallDampingForce
(
    const WallDampingForce& df
)
:
    ParticleForce<CloudType>(df),
    rate_(df.rate_)
{}


template<class CloudType>
Foam::forceSuSp Foam::WallDampingForce<CloudType>::calcNonCoupled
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
    if (rate_ > 0 && dt > 0)
    {
        value.Su() = -mass*p.U()*(1 - exp(-dt*rate_))/dt;
    }
    return value;
}


// ************************************************************************* //
