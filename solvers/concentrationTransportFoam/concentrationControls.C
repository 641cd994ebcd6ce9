/*---------------------------------------------------------------------------*\
    proppant-harness: the options of concentrationTransportFoam (see
    concentrationControls.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "concentrationControls.H"
#include "caseParameterChecks.H"
#include "OStringStream.H"
#include "Switch.H"
#include "volFields.H"

using namespace Foam::proppantParameters;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::concentrationControls::concentrationControls
(
    const dictionary& caseParameters,
    const fvMesh& mesh
)
:
    settling_(caseParameters.get<Switch>("settling")),
    slurryViscosity_(caseParameters.get<Switch>("slurryViscosity")),
    leakOffRate_(readParameter(caseParameters, "leakOffRate")),
    maxCourant_(readParameter(caseParameters, "maxCourant")),
    maxBuoyancyNumber_(readParameter(caseParameters, "maxBuoyancyNumber")),
    flowModel_(flowModelNames().get("flowModel", caseParameters)),
    boundedConvectionMode_
    (
        boundedConvectionNames().get("boundedConvection", caseParameters)
    ),
    hasConvectionBounds_(caseParameters.found("convectionBounds")),
    convectionBounds_
    (
        hasConvectionBounds_
      ? caseParameters.get<Pair<scalar>>("convectionBounds")
      : Pair<scalar>(0, 0)
    ),
    WENO5_(false),
    upwind_(false),
    timeIntegration_(sspRungeKutta::scheme::RK3),
    pressureControls_(mesh.solutionDict().subDict("concentrationTransport")),
    fullSolveAboveResidual_
    (
        pressureControls_.get<scalar>("fullSolveAboveResidual")
    ),
    maxFinalResidual_(pressureControls_.get<scalar>("maxFinalResidual")),
    pressureExtrapolationOrder_
    (
        pressureControls_.getOrDefault<label>("pressureExtrapolationOrder", 2)
    )
{
    // The scheme is the one fvSchemes gives (convectionScheme of
    // caseParameters is only substituted there): look for WENO5 in it.
    const ITstream& divC = mesh.divScheme("div(phiS,C)");
    OStringStream scheme;
    forAll(divC, i)
    {
        if (divC[i].isWord() && divC[i].wordToken() == "WENO5")
        {
            WENO5_ = true;
        }
        if (divC[i].isWord() && divC[i].wordToken() == "upwind")
        {
            upwind_ = true;
        }
        scheme << (i ? " " : "") << divC[i];
    }
    convectionScheme_ = scheme.str();

    // A fifth-order upwind-biased reconstruction is unstable with forward
    // Euler: WENO5 runs with one of the SSP Runge-Kutta schemes.
    const timeIntegrationType timeIntegration
    (
        timeIntegrationNames().get("timeIntegration", caseParameters)
    );
    switch (timeIntegration)
    {
        case timeIntegrationType::EULER:
            timeIntegration_ = sspRungeKutta::scheme::EULER;
            break;
        case timeIntegrationType::SSPRK43:
            timeIntegration_ = sspRungeKutta::scheme::SSPRK43;
            break;
        default:
            timeIntegration_ = sspRungeKutta::scheme::RK3;
            break;
    }
    if (WENO5_ && timeIntegration_ == sspRungeKutta::scheme::EULER)
    {
        WarningInFunction
            << "div(phiS,C) is WENO5, which needs a Runge-Kutta scheme: "
            << "timeIntegration " << timeIntegrationNames()[timeIntegration]
            << " replaced by RK3" << endl;
        timeIntegration_ = sspRungeKutta::scheme::RK3;
    }

    if (pressureExtrapolationOrder_ < 0 || pressureExtrapolationOrder_ > 2)
    {
        FatalIOErrorInFunction(pressureControls_)
            << "pressureExtrapolationOrder " << pressureExtrapolationOrder_
            << " is not 0, 1 or 2" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::concentrationControls::boundedConvection() const
{
    return
        boundedConvectionMode_ == boundedConvectionType::ON
     || (boundedConvectionMode_ == boundedConvectionType::AUTO && WENO5_);
}


Foam::scalar Foam::concentrationControls::stageCourant() const
{
    if (WENO5_ && timeIntegration_ == sspRungeKutta::scheme::SSPRK43)
    {
        // Linear WENO5 with SSPRK43 is stable to a step Courant number of
        // 1.74: its steps stay at 1.6 (with RK3 maxCourant's range, to 1,
        // is inside its 1.43)
        return min(maxCourant_, 0.8);
    }
    if (WENO5_ || upwind_ || boundedConvection())
    {
        return maxCourant_;
    }
    return min(maxCourant_, 0.5);
}


Foam::Pair<Foam::scalar> Foam::concentrationControls::limiterBounds
(
    const volScalarField& C,
    const scalar closePacking
) const
{
    if (hasConvectionBounds_)
    {
        return convectionBounds_;
    }
    if (settling_)
    {
        return Pair<scalar>(0, closePacking);
    }
    scalar lower = min(C.primitiveField());
    scalar upper = max(C.primitiveField());
    forAll(C.boundaryField(), patchi)
    {
        const scalarField& Cb = C.boundaryField()[patchi];
        if (Cb.size())
        {
            lower = min(lower, min(Cb));
            upper = max(upper, max(Cb));
        }
    }
    reduce(lower, minOp<scalar>());
    reduce(upper, maxOp<scalar>());
    return Pair<scalar>(lower, upper);
}


void Foam::concentrationControls::report(const Pair<scalar>& bounds) const
{
    Info<< "Convection: " << (WENO5_ ? "WENO5" : "div(phiS,C)")
        << " (" << convectionScheme_.c_str() << ")"
        << ", "
        << (
               timeIntegration_ == sspRungeKutta::scheme::EULER
             ? "forward Euler"
             : timeIntegration_ == sspRungeKutta::scheme::RK3
             ? "SSP-RK3"
             : "SSP-RK(4,3)"
           )
        << ", bounded-flux limiter " << (boundedConvection() ? "on" : "off");
    if (boundedConvection())
    {
        Info<< " with global bounds [" << bounds.first() << ", "
            << bounds.second() << "]";
    }
    Info<< "; stages at Courant <= " << stageCourant()
        << "; flow " << flowModelNames()[flowModel_] << nl << endl;
}


// ************************************************************************* //
