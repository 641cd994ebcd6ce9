/*---------------------------------------------------------------------------*\
    proppant-harness: particle force of fracturePICFoam's parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::WallDampingForce

Description
    Particle-wall damping of Zeng & Li (2020), Eq. 12: du_p/dt = ... - u_p/tauW.

    The fracture faces act on a depth-averaged parcel's velocity relative to
    the walls (not relative to the fluid), so the momentum goes to the walls:
    a non-coupled force. OpenFOAM applies non-coupled forces explicitly, and
    tauW can be shorter than the time step (viscous fluids), while the drag
    it acts with is integrated implicitly. So the damping is integrated
    together with the drag: with the drag rate b, the other forces'
    acceleration a (drag towards the fluid included) and r = 1/tauW frozen
    over the sub-step dt, du/dt = a - (b + r) u ends at
        u_exact = u_inf + (u - u_inf) exp(-(b + r) dt),  u_inf = a/(b + r),
    and Su is the force that makes OpenFOAM's step (u + dt (a + Su/m))/(1 +
    dt b) end there: exact, and the same after any number of sub-steps. Where
    (r dt)(r/b_Stokes)/2 < 1e-3 (water at 5 ms: 7.5e-4) the damping alone is
    integrated exactly instead, Su = -m u (1 - exp(-dt r))/dt, from the
    sub-step's start velocity: its fixed point is then within about that
    bound of the exact one (b is at least Stokes's 18 mu/(rho_p d^2)), and it
    does not evaluate the other forces again (the second evaluation put the
    laboratory slot's cost per parcel-step up from 3.26 to 4.54 us).
    Used everywhere, that cheap form, next to a drag much faster than the
    step (100 cP: b dt = 13, r dt = 1.35), left the parcels at 0.95 of the
    fluid's speed with one sub-step a step and 0.92 with four, against the
    model's b/(b + r) = 0.91, and the slurry front 2 % ahead.

    1/tauW (coefficient "dampingRate", 1/s; 0 = off) is derived in the case from the
    hydrodynamic wall effect on a sphere midway between two parallel walls
    (Faxen; Happel & Brenner 1965, Low Reynolds number hydrodynamics, Ch. 7):
    the Stokes drag relative to the walls grows by the factor
        f(r) = 1 / (1 - 1.004 r + 0.418 r^3 + 0.21 r^4 - 0.169 r^5),  r = d/w,
    and the part above 1 acts on u_p itself:
        1/tauW = (f(r) - 1) 18 mu / (rho_p d^2).
    For the paper's sand (d/w = 0.12) f = 1.137: tauW = 0.37 s at 1 cP and
    3.7 ms at 100 cP. wallDampingScale in caseParameters multiplies 1/tauW
    (0 switches the damping off). dampingRate is the rate at the nominal
    aperture; where the aperture varies (slotAperture) each parcel's rate
    is scaled by (f(d/w) - 1)/(f(d/aperture) - 1) of its cell's w.

    With proppant classes (parcels of several diameters and densities) the
    rate is given for referenceDiameter and referenceDensity (the case's
    dParticle and rhoParticle) and each parcel's is scaled to its own d and
    rho_p: by (f(d/w) - 1)/(f(dRef/aperture) - 1) rhoRef dRef^2/(rho_p d^2).

Usage (kinematicCloudProperties, subModels.particleForces)
    wallDamping { dampingRate 2.7; }   // 1/tauW [1/s]
    // classes: + referenceDiameter 3e-4; referenceDensity 2650;

\*---------------------------------------------------------------------------*/

#ifndef WallDampingForce_H
#define WallDampingForce_H

#include "ParticleForce.H"
#include "slotAperture.H"

namespace Foam
{

template<class CloudType>
class WallDampingForce
:
    public ParticleForce<CloudType>
{
    //- Damping rate 1/tauW [1/s]; 0 switches it off
    const scalar rate_;

    //- The slot's aperture (a mesh-level cache)
    const slotAperture& slot_;

    //- The diameter and density dampingRate is for, when the parcels differ
    //  (proppant classes); <= 0: every parcel's rate is dampingRate
    const scalar dRef_;
    const scalar rhoRef_;

    //- f(r) - 1 of Faxen's two-wall factor, r = d/w
    static scalar wallDragExcess(const scalar r);

    //- The damping's acceleration that ends the sub-step where the drag and
    //  the damping together take the parcel (see Description)
    vector withTheDrag
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc,
        const scalar rate
    ) const;

public:

    TypeName("wallDamping");

    WallDampingForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    );

    WallDampingForce(const WallDampingForce& df);

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new WallDampingForce<CloudType>(*this)
        );
    }

    virtual ~WallDampingForce() = default;

    scalar dampingRate() const { return rate_; }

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
    #include "WallDampingForce.C"
#endif

#endif
