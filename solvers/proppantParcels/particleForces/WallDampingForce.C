/*---------------------------------------------------------------------------*\
    proppant-harness: particle force wallDamping (see WallDampingForce.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallDampingForce.H"
#include "otherForces.H"

template<class CloudType>
Foam::scalar Foam::WallDampingForce<CloudType>::wallDragExcess(const scalar r)
{
    return
        1/(1 - 1.004*r + 0.418*pow3(r) + 0.21*pow4(r) - 0.169*pow5(r)) - 1;
}

template<class CloudType>
Foam::WallDampingForce<CloudType>::WallDampingForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    rate_(this->coeffs().template get<scalar>("dampingRate")),
    slot_(slotAperture::New(mesh)),
    dRef_(this->coeffs().template getOrDefault<scalar>("referenceDiameter", -1)),
    rhoRef_(this->coeffs().template getOrDefault<scalar>("referenceDensity", -1))
{
    if ((dRef_ > 0) != (rhoRef_ > 0))
    {
        FatalIOErrorInFunction(this->coeffs())
            << "referenceDiameter and referenceDensity go together (both > 0)"
            << exit(FatalIOError);
    }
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
    rate_(df.rate_),
    slot_(df.slot_),
    dRef_(df.dRef_),
    rhoRef_(df.rhoRef_)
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
        scalar rate = rate_;
        if (dRef_ > 0)
        {
            // this parcel's own diameter and density (a proppant class)
            const scalar d = p.d();
            const scalar w =
                slot_.uniform()
              ? slot_.nominal()
              : slot_.nominal()*slot_.ratio()[p.cell()];
            rate *=
                wallDragExcess(d/w)/wallDragExcess(dRef_/slot_.nominal())
               *rhoRef_*sqr(dRef_)/(p.rho()*sqr(d));
        }
        else if (!slot_.uniform())
        {
            const scalar d = p.d();
            const scalar w = slot_.nominal()*slot_.ratio()[p.cell()];
            rate *= wallDragExcess(d/w)/wallDragExcess(d/slot_.nominal());
        }
        // Alone, integrated exactly from the sub-step's start velocity, the
        // damping's fixed point next to the implicit drag (rate b) is off by
        // about (r dt)(r/b)/2 relative, and b is at least Stokes's rate: where
        // that bound is under 1e-3 (water) the cheap form, above it the one
        // integrated with the drag, which evaluates the other forces again
        const scalar stokesRate = 18*muc/(p.rho()*sqr(p.d()));
        value.Su() =
            0.5*dt*rate*rate/stokesRate < 1e-3
          ? -mass*p.U()*(1 - exp(-dt*rate))/dt
          : mass*withTheDrag(p, td, dt, mass, Re, muc, rate);
    }
    return value;
}


template<class CloudType>
Foam::vector Foam::WallDampingForce<CloudType>::withTheDrag
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc,
    const scalar rate
) const
{
    // OpenFOAM ends the sub-step at u_new = (u + dt (a + s))/(1 + dt b): a the
    // acceleration of the coupled forces (the drag towards the fluid, b its
    // implicit rate) and of the other non-coupled ones, s this force's. Over
    // the sub-step, with these frozen, du/dt = a - (b + r) u ends at
    //     u_exact = u_inf + (u - u_inf) exp(-(b + r) dt),  u_inf = a/(b + r),
    // and s is chosen to end there.
    // (the packing barrier works from everything else, this force included)
    scalar b = 0;
    const vector a
    (
        otherForcesAcceleration
        (
            this->owner(), p, td, dt, mass, Re, muc,
            [this](const ParticleForce<CloudType>& f)
            {
                return &f == this || f.type() == "packingBarrier";
            },
            b
        )
    );
    const vector& u = p.U();
    const vector uInf(a/(b + rate));
    const vector uExact(uInf + (u - uInf)*exp(-(b + rate)*dt));
    return (uExact*(1 + b*dt) - u)/dt - a;
}


// ************************************************************************* //
