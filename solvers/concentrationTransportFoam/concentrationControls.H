/*---------------------------------------------------------------------------*\
    proppant-harness: the options of concentrationTransportFoam.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::concentrationControls

Description
    Everything concentrationTransportFoam decides from its input before the
    time loop, read once:

    - constant/caseParameters (already checked against the registry by
      checkCaseParameters): settling, slurryViscosity, leakOffRate,
      maxCourant, timeIntegration, flowModel and boundedConvection (parsed
      with the registry's Enum tables), convectionBounds (optional, not a
      registry entry: verification cases give the limiter's bounds);
    - system/fvSchemes: whether div(phiS,C) is WENO5, which needs an SSP
      Runge-Kutta scheme (a hand-edited timeIntegration Euler is replaced
      by RK3, with a warning, rather than run unstable) and switches the
      bounded-flux limiter on under boundedConvection auto;
    - system/fvSolution, subdictionary concentrationTransport: the pressure
      convergence rules (fullSolveAboveResidual, maxFinalResidual,
      pressureExtrapolationOrder 0, 1 or 2) and the reference cell.

SourceFiles
    concentrationControls.C

\*---------------------------------------------------------------------------*/

#ifndef concentrationControls_H
#define concentrationControls_H

#include "fvMesh.H"
#include "Pair.H"
#include "Switch.H"
#include "proppantParameterRegistry.H"
#include "sspRungeKutta.H"

namespace Foam
{

class concentrationControls
{
    // caseParameters

        Switch settling_;
        Switch slurryViscosity_;
        scalar leakOffRate_;
        scalar maxCourant_;
        scalar maxBuoyancyNumber_;
        proppantParameters::flowModelType flowModel_;
        proppantParameters::boundedConvectionType boundedConvectionMode_;
        bool hasConvectionBounds_;
        Pair<scalar> convectionBounds_;

    // fvSchemes

        //- div(phiS,C) is WENO5
        bool WENO5_;

        //- div(phiS,C) is first-order upwind
        bool upwind_;

        //- div(phiS,C) as written, for the log
        std::string convectionScheme_;

        sspRungeKutta::scheme timeIntegration_;

    // fvSolution concentrationTransport

        const dictionary& pressureControls_;
        scalar fullSolveAboveResidual_;
        scalar maxFinalResidual_;
        label pressureExtrapolationOrder_;


public:

    concentrationControls(const dictionary& caseParameters, const fvMesh& mesh);


    // Physics

        Switch settling() const { return settling_; }
        Switch slurryViscosity() const { return slurryViscosity_; }

        //- Fluid leak-off per unit aperture volume [1/s]
        scalar leakOffRate() const { return leakOffRate_; }

        //- phiS stays the flux of the initial Us: no pressure solve
        bool prescribedFlow() const
        {
            return flowModel_ == proppantParameters::flowModelType::PRESCRIBED;
        }

    // Concentration update

        //- Courant limit of each forward-Euler stage of the explicit
        //  update (sub-cycled above): maxCourant, at most 0.5 for a TVD
        //  scheme without the bounded-flux limiter (the TVD bound of a
        //  flux-limited forward-Euler step; upwind is monotone to 1) and at
        //  most 0.8 for WENO5 with SSPRK43 (a step of 1.6, inside the 1.74
        //  to which linear WENO5 is stable with it)
        scalar stageCourant() const;
        scalar maxBuoyancyNumber() const { return maxBuoyancyNumber_; }

        //- The explicit time integrator: forward Euler, SSP-RK3 or
        //  SSP-RK(4,3)
        sspRungeKutta timeIntegration() const
        {
            return sspRungeKutta(timeIntegration_);
        }

        //- Limit each stage's flux toward upwind to stay within bounds
        bool boundedConvection() const;

        //- The limiter's global bounds: convectionBounds if given, else
        //  [0, closePacking] with settling (the bank packs to closePacking),
        //  else the range of the initial and boundary values of C (without
        //  settling the exact solution keeps them: the maximum principle)
        Pair<scalar> limiterBounds
        (
            const volScalarField& C,
            const scalar closePacking
        ) const;

        //- One log line: scheme, time integration, limiter, flow model
        void report(const Pair<scalar>& bounds) const;

    // Pressure solve

        const dictionary& pressureControls() const { return pressureControls_; }
        scalar fullSolveAboveResidual() const { return fullSolveAboveResidual_; }
        scalar maxFinalResidual() const { return maxFinalResidual_; }
        label pressureExtrapolationOrder() const
        {
            return pressureExtrapolationOrder_;
        }
};

} // End namespace Foam

#endif
