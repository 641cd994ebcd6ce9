/*---------------------------------------------------------------------------*\
    proppant-harness: checks of the case input that both solvers share.

    A case edited by hand and rerun with ./Allrun is checked here against the
    same ranges as the harness's own parameters (harness/config.py), so that a
    value out of range stops the run at start-up with a message naming the
    entry and the range, instead of running on (C above close packing) or
    never advancing (deltaT 0).
\*---------------------------------------------------------------------------*/

#ifndef caseParameterChecks_H
#define caseParameterChecks_H

#include "dictionary.H"
#include "Time.H"
#include "volFields.H"

namespace Foam
{

class proppantClosures;

//- Read a scalar entry; a value outside [minValue, maxValue] is a fatal
//  error naming the entry and the range. Without a default the entry must
//  be present.
scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue,
    const scalar defaultValue = -GREAT
);

//- Injection, leak-off and time controls of constant/caseParameters (those
//  present), and the time step the run actually uses (system/controlDict).
void checkCaseParameters
(
    const dictionary& caseParameters,
    const proppantClosures& closures,
    const Time& runTime
);

//- A particle volume fraction field (cells and patches) within
//  [0, closePacking].
void checkVolumeFraction
(
    const volScalarField& C,
    const proppantClosures& closures
);

} // End namespace Foam

#endif
