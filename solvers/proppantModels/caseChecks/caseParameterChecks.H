/*---------------------------------------------------------------------------*\
    proppant-harness: start-up checks of a case's input, against the
    parameter registry.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    A case edited by hand and rerun with ./Allrun is checked here against the
    registry the harness itself validates with (harness/case/parameters.py,
    seen from C++ through the header harness/case/codegen.py writes at build
    time: proppantParameterRegistry.H). A value the harness would refuse
    stops the run at start-up with the harness's own words (capitalised),
    instead of running on (C above close packing) or never advancing
    (deltaT 0). Nothing here retypes a range, a default or a choice.

SourceFiles
    caseParameterChecks.C

\*---------------------------------------------------------------------------*/

#ifndef caseParameterChecks_H
#define caseParameterChecks_H

#include "dictionary.H"
#include "Time.H"
#include "volFields.H"

namespace Foam
{

class proppantClosures;

//- A numeric registry entry of dict, checked against its range (and for a
//  whole number where the registry says so). Absent: the registry default
//  if the entry is optional, else the usual missing-entry error. A name the
//  registry does not know is a FatalError (a solver may read no parameter
//  the registry does not declare). The gravity entry reads as the magnitude
//  of its vector.
scalar readParameter(const dictionary& dict, const word& name);

//- Every registry entry present in caseParameters: numeric ranges, whole
//  numbers, switches, choices, the relations between entries that concern
//  this application (the solver's name) and the choices that need another;
//  then the time step the run really uses (system/controlDict may set its
//  own) against the deltaT range.
void checkCaseParameters
(
    const dictionary& caseParameters,
    const Time& runTime,
    const word& application
);

//- The time step against maxParticleCourant: deltaT times the faster of the
//  inlet velocity and a single grain's settling speed, over the smaller cell
//  size, as harness/case/case.py checks it.
void checkTimeStep
(
    const dictionary& caseParameters,
    const Time& runTime,
    const proppantClosures& closures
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
