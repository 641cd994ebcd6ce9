/*---------------------------------------------------------------------------*\
    proppant-harness: the proppant balance file both solvers write.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The proppant balance file both solvers write every step:
    postProcessing/proppantBalance/<startTime>/proppantBalance.dat, with the
    given header lines (each prefixed "# "). Only the master opens it; the
    other ranks get an empty pointer.

\*---------------------------------------------------------------------------*/

#ifndef proppantBalanceFile_H
#define proppantBalanceFile_H

#include "OFstream.H"
#include "Time.H"

namespace Foam
{

autoPtr<OFstream> proppantBalanceFile
(
    const Time& runTime,
    const wordList& columns,
    const string& units
);

} // End namespace Foam

#endif
