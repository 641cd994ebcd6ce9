/*---------------------------------------------------------------------------*\
    proppant-harness: the options of fracturePICFoam (see
    fracturePICControls.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fracturePICControls.H"
#include "caseParameterChecks.H"
#include <cmath>

Foam::fracturePICControls::fracturePICControls(const dictionary& caseParameters)
:
    g_("g", dimAcceleration, caseParameters.get<vector>("gravity")),
    aperture_("aperture", dimLength, readParameter(caseParameters, "aperture")),
    leakOffRate_
    (
        "leakOffRate", dimless/dimTime,
        readParameter(caseParameters, "leakOffRate")
    ),
    minFluidFraction_(readParameter(caseParameters, "minFluidFraction")),
    wallFriction_(caseParameters.get<Switch>("wallFriction")),
    randomSeed_(label(std::round(readParameter(caseParameters, "randomSeed"))))
{}


// ************************************************************************* //
