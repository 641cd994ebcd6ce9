/*---------------------------------------------------------------------------*\
    proppant-harness: particle force of fracturePICFoam's parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::ParticleStressForce

Description
    Particle normal stress of Eq. 12, -grad(tau_p)/(alpha_p rho_p), with the
    Harris & Crighton (1994) stress switched on over the packing band,
        tau_p = ramp(alpha) pSolid alpha^beta
                / max(alphaPacked - alpha, eps (1 - alpha)),
    ramp the packing ramp (proppantModels/closures/packingRamp.H: 0 below
    alphaPacked - onsetWidth, 1 at alphaPacked; onsetWidth 0 gives the plain
    Harris-Crighton stress). Why the onset: the plain stress is not small
    in a dense suspension (31 Pa at alpha = 0.5 with pSolid 100 Pa, a bed's
    weight over a few centimetres), so a settled bed stood graded from 0.5 to
    0.57 instead of packing, and its top, rising far faster than Kynch's
    front, overran the suspension above it (settling 18 % slow at C0 = 0.5).
    With the onset the parcels bear each other's weight only in the band in
    which the concentration method stops settling. The stress is then no
    longer the suspension's stabiliser against parcel clustering: the
    averaging's smoothing is (cloudInCell smoothingWidth).
    Applied as a particle force, so that OpenFOAM integrates it together with
    the drag, implicitly: in a viscous fluid the drag relaxes the parcel within
    a fraction of the step and the stress moves it by a/b, not by dt a.

    Why not OpenFOAM's MPPIC packing models: they add dt grad(tau)/(alpha rho)
    to the parcel velocity as a separate correction the drag never sees, which
    overstates the stress by dt/tau_p (about 20 at 100 cP for the paper's sand:
    it slowed a uniform suspension's settling by 30 %); the implicit one also
    hung in particle tracking or died with SIGFPE once a cell passed packing.

    tau_p is a cell field of the particle fraction, rebuilt each step
    (cacheFields) from the mesh's field `fraction` (default particleFraction:
    the field fracturePICFoam registers, the one its fluid sees). Its
    gradient is evaluated at the parcel: the cell gradient G at the centre,
    blended towards each face's normal gradient at that face,
        grad tau(x) = G + sum_f w_f (snGrad_f - G.n_f) n_f,
        w_f = max((x - C).n_f, 0) / ((C_f - C).n_f),
    so that a dense cell between dilute ones (a checkerboard, to which any
    cell-centred gradient is blind) pushes its parcels out on both sides.
    Non-coupled: a stress inside the particle phase.

    Limit: past packing the stress is so stiff (eps branch) that it would fire
    parcels at metres per second, and a parcel that fast spins in OpenFOAM's
    particle tracking (the silent hang). The acceleration is therefore capped
    so that the velocity it adds in one step moves a parcel at most
    maxCellFraction of its cell: |a| <= maxCellFraction delta/dt^2
    (particleStressMaxCellFraction in caseParameters, 0.25 by default).

Usage (kinematicCloudProperties, subModels.particleForces)
    particleStress
    {
        alphaPacked     $closePacking;
        pSolid          $particleStressPSolid;
        beta            $particleStressBeta;
        eps             $particleStressEps;
        maxCellFraction $particleStressMaxCellFraction;
        onsetWidth      $packingCutoffWidth;  // optional, 0 by default
        fraction        particleFraction;   // optional, the default
    }

\*---------------------------------------------------------------------------*/

#ifndef ParticleStressForce_H
#define ParticleStressForce_H

#include "ParticleForce.H"
#include "volFields.H"
#include "particleFractionLookup.H"

namespace Foam
{

template<class CloudType>
class ParticleStressForce
:
    public ParticleForce<CloudType>
{
    const scalar alphaPacked_;
    const scalar pSolid_;
    const scalar beta_;
    const scalar eps_;
    const scalar maxCellFraction_;
    const scalar onsetWidth_;

    //- Name of the particle fraction field on the mesh
    const word fractionName_;

    //- The cloud's particle density rho0 [kg/m3]; a parcel of another
    //  (a proppant class) scales its acceleration by rho0/rho_p
    scalar rhoCloud_;

    //- Cell size in the solved directions [m]
    scalarField delta_;

    //- Per cell: the cell gradient of tau_p, and 1/(alpha_p rho_p) [Pa/m, m3/kg]
    vectorField gradTau_;
    scalarField inverseBulkDensity_;

    //- Per face: the normal gradient of tau_p along Sf [Pa/m]
    scalarField snGradTau_;

    //- Largest acceleration of each cell [m/s^2]
    scalarField maxAcceleration_;

    //- Cells with a stress gradient in them or across a face (the force is
    //  exactly zero in the others)
    boolList stressed_;

public:

    TypeName("particleStress");

    ParticleStressForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    );

    ParticleStressForce(const ParticleStressForce& ps);

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new ParticleStressForce<CloudType>(*this)
        );
    }

    virtual ~ParticleStressForce() = default;

    //- Harris-Crighton stress [Pa] at particle fraction alpha
    scalar tau(const scalar alpha) const;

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
    #include "ParticleStressForce.C"
#endif

#endif
