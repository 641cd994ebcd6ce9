/*---------------------------------------------------------------------------*\
    proppant-harness: the closures of Zeng & Li (2020) that both solvers use.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::proppantClosures

Description
    The closures of Zeng & Li (2020) in one place:
      - Barree-Conway slurry viscosity, Eq. (16):
            mu(C) = mu0 / (1 - C/Ccp)^n,   n = 1.82
        capped at maxViscosityRatio*mu0 so that a packed bank has a finite
        (tiny) mobility instead of a division by zero;
      - Wen-Yu drag, Eqs. (17)-(18), in the form of OpenFOAM's WenYuDrag:
        drag per unit particle mass (1/s)
            D = 0.75 CdRe(alpha_f Re) mu alpha_f^-3.65 / (rho_p d^2),
            Re = rho_f |u_f - u_p| d / mu
        (alpha_f^-3.65 = the paper's alpha_f^-2.65 times the 1/alpha_f that
        turns the fluid buoyancy into the mixture buoyancy);
      - the hindered terminal slip speed v(C) that solves D(v) v = g',
        g' = (1 - rho_f/rho_p)|g|, by safeguarded Newton iteration;
      - the packing cut-off f(C): 1 below Ccp - packingCutoffWidth, a cubic
        smooth step to 0 at Ccp, so settling stops smoothly at close packing;
      - the slot wall friction over its laminar (cubic-law) value at the gap
        Reynolds number Re_w = rho |u| w / mu: 1 for wallFrictionLaw laminar
        (the paper's); for dean the larger of the laminar skin friction
        12/Re_w and Dean's (1978) turbulent channel-flow correlation
        a Re_w^-b (a = 0.073, b = 0.25), phi = max(1, a Re_w^(1-b)/12):
        continuous, laminar below Re_w = 900.5.

    All coefficients come from one dictionary (the case's caseParameters),
    read through the parameter registry (readParameter: its ranges, and its
    defaults for the optional viscosityExponent, maxViscosityRatio,
    packingCutoffWidth and hinderedExponent): rhoFluid, muFluid,
    rhoParticle, dParticle, closePacking, gravity (the magnitude of the
    vector).

    Python mirror: harness/closures.py (tests hold the two together).

\*---------------------------------------------------------------------------*/

#ifndef proppantClosures_H
#define proppantClosures_H

#include "dictionary.H"
#include "volFields.H"
#include "proppantParameterRegistry.H"

namespace Foam
{

class proppantClosures
{
    // Private data

        scalar rhoFluid_;
        scalar muFluid_;
        scalar rhoParticle_;
        scalar dParticle_;
        scalar closePacking_;
        scalar gravity_;
        scalar viscosityExponent_;
        scalar maxViscosityRatio_;
        scalar packingCutoffWidth_;
        scalar hinderedExponent_;
        proppantParameters::wallFrictionLawType wallFrictionLaw_;
        scalar turbulentFrictionCoefficient_;
        scalar turbulentFrictionExponent_;


public:

    // Constructors

        //- Construct from the case parameter dictionary
        explicit proppantClosures(const dictionary& dict);

        //- One proppant class of a mixture: the mixture's fluid and
        //  constants, the class's rhoParticle and dParticle (its
        //  proppantClasses sub-dictionary, checked against the registry)
        proppantClosures
        (
            const proppantClosures& mixture,
            const dictionary& classDict
        );


    // Access

        scalar rhoFluid() const { return rhoFluid_; }
        scalar muFluid() const { return muFluid_; }
        scalar rhoParticle() const { return rhoParticle_; }
        scalar dParticle() const { return dParticle_; }
        scalar closePacking() const { return closePacking_; }
        scalar gravity() const { return gravity_; }
        scalar hinderedExponent() const { return hinderedExponent_; }

        //- Reduced gravity on a particle in the fluid, (1 - rho_f/rho_p) g
        scalar reducedGravity() const
        {
            return (1 - rhoFluid_/rhoParticle_)*gravity_;
        }


    // Closures at a point

        //- Barree-Conway slurry viscosity at concentration C [Pa s]
        scalar viscosity(const scalar C) const;

        //- Wen-Yu drag coefficient CdRe = Cd*Re as a function of Re
        static scalar CdRe(const scalar Re);

        //- Wen-Yu drag per unit particle mass [1/s] at slip speed and C,
        //  in a fluid of viscosity mu
        scalar drag(const scalar slip, const scalar C, const scalar mu) const;

        //- Hindered terminal slip speed [m/s] at C, in a fluid of viscosity mu
        scalar hinderedSlip(const scalar C, const scalar mu) const;

        //- The slip speed [m/s] at which the drag per unit particle mass
        //  balances the acceleration gPrime (hinderedSlip: the reduced
        //  gravity); 0 for gPrime <= 0
        scalar terminalSlip
        (
            const scalar C,
            const scalar mu,
            const scalar gPrime
        ) const;

        //- Smooth packing cut-off in [0, 1]: 1 far from packing, 0 at Ccp
        scalar packingCutoff(const scalar C) const;

        //- Wall friction over the laminar cubic law's at gap Reynolds
        //  number Re = rho |u| w / mu
        scalar frictionRatio(const scalar Re) const;

        //- Whether the friction depends on the flow (not the laminar law)
        bool flowDependentFriction() const
        {
            return
                wallFrictionLaw_
             != proppantParameters::wallFrictionLawType::LAMINAR;
        }

        //- Settling (slip) speed used by the concentration method [m/s]
        scalar settlingSpeed(const scalar C) const
        {
            return hinderedSlip(C, muFluid_)*packingCutoff(C);
        }


    // Closures on fields

        tmp<volScalarField> viscosity(const volScalarField& C) const;
        tmp<volScalarField> frictionRatio(const volScalarField& Re) const;
        tmp<volScalarField> settlingSpeed(const volScalarField& C) const;
};

} // End namespace Foam

#endif
