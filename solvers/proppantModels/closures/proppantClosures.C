/*---------------------------------------------------------------------------*\
    proppant-harness: the closures of Zeng & Li (2020), see proppantClosures.H.
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "proppantClosures.H"
#include "packingRamp.H"
#include "caseParameterChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::proppantClosures::proppantClosures(const dictionary& dict)
:
    // Ranges and the defaults of the optional constants: the registry's
    rhoFluid_(readParameter(dict, "rhoFluid")),
    muFluid_(readParameter(dict, "muFluid")),
    rhoParticle_(readParameter(dict, "rhoParticle")),
    dParticle_(readParameter(dict, "dParticle")),
    closePacking_(readParameter(dict, "closePacking")),
    gravity_(readParameter(dict, "gravity")),
    viscosityExponent_(readParameter(dict, "viscosityExponent")),
    maxViscosityRatio_(readParameter(dict, "maxViscosityRatio")),
    packingCutoffWidth_(readParameter(dict, "packingCutoffWidth")),
    hinderedExponent_(readParameter(dict, "hinderedExponent")),
    wallFrictionLaw_(proppantParameters::read_wallFrictionLaw(dict)),
    turbulentFrictionCoefficient_
    (
        readParameter(dict, "turbulentFrictionCoefficient")
    ),
    turbulentFrictionExponent_(readParameter(dict, "turbulentFrictionExponent"))
{}


Foam::proppantClosures::proppantClosures
(
    const proppantClosures& mixture,
    const dictionary& classDict
)
:
    proppantClosures(mixture)
{
    rhoParticle_ = readParameter(classDict, "rhoParticle");
    dParticle_ = readParameter(classDict, "dParticle");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::proppantClosures::viscosity(const scalar C) const
{
    const scalar x = C/closePacking_;
    if (x < 1e-5)
    {
        // Nearly clear fluid (much of a slot): the series of (1 - x)^-n to
        // second order is exact to 1e-14 here and saves a pow per cell.
        const scalar n = viscosityExponent_;
        return muFluid_*(1 + n*x*(1 + 0.5*(n + 1)*x));
    }
    const scalar free = 1 - x;
    if (free <= 0)
    {
        return muFluid_*maxViscosityRatio_;
    }
    return muFluid_*min(pow(free, -viscosityExponent_), maxViscosityRatio_);
}


Foam::scalar Foam::proppantClosures::frictionRatio(const scalar Re) const
{
    if (!flowDependentFriction() || Re <= 0)
    {
        return 1;
    }
    // Dean's c_f = a Re^-b over the laminar 12/Re
    return max
    (
        scalar(1),
        turbulentFrictionCoefficient_
       *pow(Re, 1 - turbulentFrictionExponent_)/12
    );
}


Foam::scalar Foam::proppantClosures::CdRe(const scalar Re)
{
    if (Re > 1000)
    {
        return 0.44*Re;
    }
    return 24*(1 + 0.15*pow(Re, 0.687));
}


Foam::scalar Foam::proppantClosures::drag
(
    const scalar slip,
    const scalar C,
    const scalar mu
) const
{
    const scalar alphaf = 1 - C;
    const scalar Re = rhoFluid_*mag(slip)*dParticle_/mu;
    return
        0.75*CdRe(alphaf*Re)*mu*pow(alphaf, -hinderedExponent_)
       /(rhoParticle_*sqr(dParticle_));
}


Foam::scalar Foam::proppantClosures::hinderedSlip
(
    const scalar C,
    const scalar mu
) const
{
    return terminalSlip(C, mu, reducedGravity());
}


Foam::scalar Foam::proppantClosures::terminalSlip
(
    const scalar C,
    const scalar mu,
    const scalar gPrime
) const
{
    // Solve F(v) = D(v) v - g' = 0. F is increasing and convex in v, and
    // CdRe >= 24 puts the root below the Stokes speed: Newton from the
    // Stokes speed, kept inside the bracket [lo, hi] by bisection.
    if (gPrime <= 0)
    {
        return 0;
    }
    const scalar alphaf = 1 - C;
    const scalar a =
        0.75*mu*pow(alphaf, -hinderedExponent_)
       /(rhoParticle_*sqr(dParticle_));
    const scalar ReOverV = alphaf*rhoFluid_*dParticle_/mu;

    scalar lo = 0;
    scalar hi = gPrime/(24*a);
    scalar v = hi;
    for (label iter = 0; iter < 200; ++iter)
    {
        const scalar Re = ReOverV*v;
        const scalar F = a*CdRe(Re)*v - gPrime;
        if (F > 0) { hi = v; } else { lo = v; }

        const scalar dCdRe =
            Re > 1000 ? 0.44 : 24*0.15*0.687*pow(max(Re, VSMALL), -0.313);
        const scalar dF = a*(CdRe(Re) + v*dCdRe*ReOverV);
        scalar vNew = v - F/dF;
        if (!(vNew > lo && vNew < hi))
        {
            vNew = 0.5*(lo + hi);
        }
        if (mag(vNew - v) <= 1e-15*v || hi - lo <= 1e-15*hi)
        {
            return vNew;
        }
        v = vNew;
    }
    return v;
}


Foam::scalar Foam::proppantClosures::packingCutoff(const scalar C) const
{
    return 1 - packingRamp(C, closePacking_, packingCutoffWidth_);
}


namespace
{

// A point closure applied to every cell and boundary face of a field
template<class Closure>
Foam::tmp<Foam::volScalarField> cellByCell
(
    const Foam::volScalarField& x,
    const Foam::word& name,
    const Foam::dimensionSet& dims,
    const Closure& closure
)
{
    using namespace Foam;
    tmp<volScalarField> tresult
    (
        new volScalarField
        (
            IOobject(name, x.mesh().time().timeName(), x.mesh()),
            x.mesh(),
            dimensionedScalar(name, dims, Zero)
        )
    );
    volScalarField& result = tresult.ref();
    forAll(x, i) { result[i] = closure(x[i]); }
    forAll(x.boundaryField(), patchi)
    {
        const fvPatchScalarField& xp = x.boundaryField()[patchi];
        fvPatchScalarField& rp = result.boundaryFieldRef()[patchi];
        forAll(xp, facei) { rp[facei] = closure(xp[facei]); }
    }
    return tresult;
}

} // End anonymous namespace


Foam::tmp<Foam::volScalarField>
Foam::proppantClosures::viscosity(const volScalarField& C) const
{
    return cellByCell
    (
        C, "muSlurry", dimDynamicViscosity,
        [this](const scalar c) { return viscosity(c); }
    );
}


Foam::tmp<Foam::volScalarField>
Foam::proppantClosures::frictionRatio(const volScalarField& Re) const
{
    return cellByCell
    (
        Re, "frictionRatio", dimless,
        [this](const scalar r) { return frictionRatio(r); }
    );
}


Foam::tmp<Foam::volScalarField>
Foam::proppantClosures::settlingSpeed(const volScalarField& C) const
{
    return cellByCell
    (
        C, "settlingSpeed", dimVelocity,
        [this](const scalar c) { return settlingSpeed(c); }
    );
}


// ************************************************************************* //
