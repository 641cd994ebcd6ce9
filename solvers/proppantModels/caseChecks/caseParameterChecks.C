/*---------------------------------------------------------------------------*\
    proppant-harness: start-up checks of a case's input (see
    caseParameterChecks.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "caseParameterChecks.H"
#include "processorFvPatch.H"
#include "proppantClosures.H"
#include "proppantParameterRegistry.H"
#include "OStringStream.H"
#include "Switch.H"
#include "stringOps.H"

namespace
{

using namespace Foam;
using namespace Foam::proppantParameters;

// The registry's numeric entry of that name, or nullptr
const scalarEntry* findScalarEntry(const word& name)
{
    for (const scalarEntry* e = scalarEntries; e->name; ++e)
    {
        if (name == e->name)
        {
            return e;
        }
    }
    return nullptr;
}


// The entry's tokens (the entry must be present)
const ITstream& entryTokens(const dictionary& dict, const word& name)
{
    return dict.findEntry(name)->stream();
}


// The entry's tokens joined by single spaces: how the registry writes a
// choice ("limitedLinear 1") and how the messages show a word value.
std::string joined(const dictionary& dict, const word& name)
{
    const ITstream& is = entryTokens(dict, name);
    OStringStream os;
    forAll(is, i)
    {
        os << (i ? " " : "") << is[i];
    }
    return os.str();
}


// "[low, high] unit": an allowed range as the harness words it
std::string rangeText(const scalar low, const scalar high, const char* unit)
{
    OStringStream os;
    os << '[' << low << ", " << high << ']';
    if (*unit)
    {
        os << ' ' << unit;
    }
    return os.str();
}


// The value of a numeric entry that is present, checked
scalar checkedValue(const dictionary& dict, const scalarEntry& e)
{
    const scalar value =
        e.downwardVector
      ? mag(dict.get<vector>(e.name))
      : dict.get<scalar>(e.name);

    // Python refuses a fraction for a whole-number entry before it looks at
    // the range; so do we.
    if (e.integer && value != std::round(value))
    {
        FatalIOErrorInFunction(entryTokens(dict, e.name))
            << "Parameter '" << e.name << "' = " << value
            << " is not a whole number" << exit(FatalIOError);
    }
    // Written so that NaN fails too
    if (!(value >= e.low && value <= e.high))
    {
        FatalIOErrorInFunction(entryTokens(dict, e.name))
            << "Parameter '" << e.name << "' = " << value
            << " is outside the allowed range "
            << rangeText(e.low, e.high, e.unit).c_str() << exit(FatalIOError);
    }
    return value;
}


void checkSwitch(const dictionary& dict, const word& name)
{
    // Parsed here rather than by Switch's reader, so that a bad word gets
    // the registry's message instead of OpenFOAM's.
    const ITstream& is = entryTokens(dict, name);
    bool valid = false;
    if (is.size() == 1)
    {
        const token& t = is[0];
        valid =
            (t.isWord() && Switch(t.wordToken(), true).valid())
         || (t.isLabel() && (t.labelToken() == 0 || t.labelToken() == 1));
    }
    if (!valid)
    {
        FatalIOErrorInFunction(is)
            << "Parameter '" << name << "' = " << joined(dict, name).c_str()
            << " is not allowed; allowed: on or off (true or false)"
            << exit(FatalIOError);
    }
}


void checkChoice(const dictionary& dict, const choiceEntry& c)
{
    const std::string value(joined(dict, c.name));
    for (const char* const* s = c.choices; *s; ++s)
    {
        if (value == *s)
        {
            return;
        }
    }
    OStringStream allowed;
    for (const char* const* s = c.choices; *s; ++s)
    {
        allowed << (s == c.choices ? "" : ", ") << *s;
    }
    FatalIOErrorInFunction(entryTokens(dict, c.name))
        << "Parameter '" << c.name << "' = " << value.c_str()
        << " is not allowed; allowed: one of " << allowed.str().c_str()
        << exit(FatalIOError);
}


void checkRelation(const dictionary& dict, const scalarRelation& r)
{
    const scalar left = readParameter(dict, r.left);
    const bool perCell = *r.per;
    const scalar right =
        perCell
      ? readParameter(dict, r.right)/readParameter(dict, r.per)
      : readParameter(dict, r.right);
    const std::string op(r.op);
    const bool holds =
        op == "<" ? left < right
      : op == "<=" ? left <= right
      : left >= right;
    if (!holds)
    {
        const char* words =
            op == "<" ? "must be below"
          : op == "<=" ? "must be at most"
          : "must be at least";
        OStringStream why;
        if (*r.why)
        {
            why << " (" << r.why << ')';
        }
        FatalIOErrorInFunction(entryTokens(dict, r.left))
            << "Parameter '" << r.left << "' = " << left << ' ' << words
            << ' ' << r.right << (perCell ? "/" : "") << r.per << " = " << right
            << why.str().c_str() << exit(FatalIOError);
    }
}


// Whether the relation concerns this solver (its list is empty or names it)
bool concerns(const scalarRelation& r, const word& application)
{
    if (!*r.solvers)
    {
        return true;
    }
    for (const auto& s : stringOps::splitSpace(std::string(r.solvers)))
    {
        if (s.str() == application)
        {
            return true;
        }
    }
    return false;
}


void checkRequirement(const dictionary& dict, const choiceRequirement& r)
{
    if (joined(dict, r.name) != r.value)
    {
        return;
    }
    const std::string other(joined(dict, r.required));
    const auto allowed = stringOps::splitSpace(std::string(r.requiredValues));
    std::string listed;
    for (const auto& value : allowed)
    {
        if (value.str() == other)
        {
            return;
        }
        listed += (listed.empty() ? "" : " or ") + value.str();
    }
    FatalIOErrorInFunction(entryTokens(dict, r.name))
        << "Parameter '" << r.name << "' = " << r.value << " needs "
        << r.required << ' ' << listed.c_str() << " (" << r.why
        << "), not " << other.c_str() << exit(FatalIOError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::readParameter(const dictionary& dict, const word& name)
{
    const proppantParameters::scalarEntry* e = findScalarEntry(name);
    if (!e)
    {
        FatalErrorInFunction
            << "'" << name << "' is not a numeric parameter of the registry"
            << " (harness/case/parameters.py)" << exit(FatalError);
    }
    if (!dict.found(name) && e->optional)
    {
        return e->defaultValue;
    }
    // Absent and required: get() stops with the usual missing-entry error.
    return checkedValue(dict, *e);
}


void Foam::checkCaseParameters
(
    const dictionary& caseParameters,
    const Time& runTime,
    const word& application
)
{
    using namespace proppantParameters;
    auto present = [&](const char* name) { return caseParameters.found(name); };

    for (const scalarEntry* e = scalarEntries; e->name; ++e)
    {
        if (present(e->name))
        {
            checkedValue(caseParameters, *e);
        }
    }
    for (const char* const* s = switchEntries; *s; ++s)
    {
        if (present(*s))
        {
            checkSwitch(caseParameters, *s);
        }
    }
    for (const choiceEntry* c = choiceEntries; c->name; ++c)
    {
        if (present(c->name))
        {
            checkChoice(caseParameters, *c);
        }
    }
    for (const scalarRelation* r = scalarRelations; r->left; ++r)
    {
        if
        (
            concerns(*r, application)
         && present(r->left) && present(r->right) && (!*r->per || present(r->per))
        )
        {
            checkRelation(caseParameters, *r);
        }
    }
    for (const choiceRequirement* r = choiceRequirements; r->name; ++r)
    {
        if (present(r->name) && present(r->required))
        {
            checkRequirement(caseParameters, *r);
        }
    }

    // system/controlDict may set its own deltaT: a zero step never advances.
    const scalarEntry& dtRange = *findScalarEntry("deltaT");
    const scalar dt = runTime.deltaTValue();
    if (!(dt >= dtRange.low && dt <= dtRange.high))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "deltaT = " << dt << " (system/controlDict) is outside the"
            << " allowed range "
            << rangeText(dtRange.low, dtRange.high, dtRange.unit).c_str()
            << exit(FatalIOError);
    }
}


void Foam::checkTimeStep
(
    const dictionary& caseParameters,
    const Time& runTime,
    const proppantClosures& closures
)
{
    // The fastest the slurry or a grain moves: the inlet flow, or a single
    // grain settling in clear fluid (the hindered slip at C = 0).
    const scalar speed =
        max
        (
            readParameter(caseParameters, "inletVelocity"),
            closures.hinderedSlip(0, closures.muFluid())
        );
    const scalar cell =
        min
        (
            readParameter(caseParameters, "length")
           /readParameter(caseParameters, "cellsX"),
            readParameter(caseParameters, "height")
           /readParameter(caseParameters, "cellsY")
        );
    const scalar limit = readParameter(caseParameters, "maxParticleCourant");
    const scalar dt = runTime.deltaTValue();
    const scalar cells = speed*dt/cell;
    if (cells > limit)
    {
        FatalIOErrorInFunction(caseParameters)
            << "Parameter 'deltaT' = " << dt << " moves the inlet flow or a"
            << " settling grain " << cells << " cells in one step, more than"
            << " maxParticleCourant = " << limit << ": shorten deltaT (to at"
            << " most " << limit*cell/speed << " s) or raise maxParticleCourant"
            << exit(FatalIOError);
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
    // The slot's own patches (alike on every processor; a processor patch
    // holds the neighbour's cell values, checked there)
    forAll(C.boundaryField(), patchi)
    {
        const fvPatchScalarField& Cp = C.boundaryField()[patchi];
        if (!isA<processorFvPatch>(Cp.patch()))
        {
            check(Cp, "patch " + Cp.patch().name());
        }
    }
}


// ************************************************************************* //
