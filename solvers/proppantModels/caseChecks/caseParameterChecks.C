/*---------------------------------------------------------------------------*\
    proppant-harness: checks of the case input (see caseParameterChecks.H).
\*---------------------------------------------------------------------------*/

#include "caseParameterChecks.H"
#include "proppantClosures.H"

Foam::scalar Foam::readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue,
    const scalar defaultValue
)
{
    scalar value = defaultValue;
    if (defaultValue == -GREAT || dict.found(key))
    {
        value = dict.get<scalar>(key);
    }
    if (!(value >= minValue && value <= maxValue))
    {
        FatalIOErrorInFunction(dict)
            << "Parameter '" << key << "' = " << value
            << " is outside the allowed range [" << minValue << ", "
            << maxValue << "] (SI units)" << exit(FatalIOError);
    }
    return value;
}


void Foam::checkCaseParameters
(
    const dictionary& caseParameters,
    const proppantClosures& closures,
    const Time& runTime
)
{
    // name, lower, upper: the ranges of harness/config.py (a test compares them)
    const scalar Ccp = closures.closePacking();
    const std::initializer_list<std::tuple<const char*, scalar, scalar>> ranges
    {
        {"length", 1e-3, 1e4},
        {"height", 1e-3, 1e3},
        {"aperture", 1e-5, 0.1},
        {"inletVelocity", 0, 100},
        {"inletConcentration", 0, Ccp},
        {"initialConcentration", 0, Ccp},
        {"leakOffRate", 0, 1e3},
        {"parcelsPerCell", 0.1, 1e4},
        {"wallDampingScale", 0, 1e3},
        {"minFluidFraction", 0.01, 0.9},
        {"particleStressPSolid", 1e-3, 1e6},
        {"particleStressBeta", 1, 10},
        {"particleStressEps", 1e-9, 1},
        {"endTime", 1e-6, 1e6},
        {"deltaT", 1e-8, 10},
        {"writeInterval", 1e-6, 1e6},
        {"maxCourant", 1e-3, 1}
    };
    for (const auto& r : ranges)
    {
        if (caseParameters.found(std::get<0>(r)))
        {
            readInRange
            (
                caseParameters, std::get<0>(r), std::get<1>(r), std::get<2>(r)
            );
        }
    }

    // system/controlDict may set its own deltaT: a zero step never advances.
    const scalar dt = runTime.deltaTValue();
    if (!(dt >= 1e-8 && dt <= 10))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "deltaT = " << dt << " (system/controlDict) is outside the"
            << " allowed range [1e-08, 10] s" << exit(FatalIOError);
    }
}


void Foam::checkVolumeFraction
(
    const volScalarField& C,
    const proppantClosures& closures
)
{
    // Round-off below 0 or above Ccp is tolerated, as the solvers do.
    const scalar tol = 1e-9;
    const scalar Ccp = closures.closePacking();
    auto check = [&](const scalarField& f, const word& where)
    {
        const scalar lo = gMin(f);
        const scalar hi = gMax(f);
        if (lo < -tol || hi > Ccp + tol)
        {
            FatalErrorInFunction
                << "Field " << C.name() << " at time "
                << C.mesh().time().timeName() << ", " << where
                << ": values in [" << lo << ", " << hi << "] are outside the"
                << " allowed range [0, " << Ccp << "] (closePacking)"
                << exit(FatalError);
        }
    };
    check(C.primitiveField(), "cells");
    forAll(C.boundaryField(), patchi)
    {
        const fvPatchScalarField& Cp = C.boundaryField()[patchi];
        check(Cp, "patch " + Cp.patch().name());
    }
}
