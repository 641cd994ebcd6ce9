/*---------------------------------------------------------------------------*\
    proppant-harness: the proppant balance file both solvers write.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The proppant balance file both solvers write every step:
    postProcessing/proppantBalance/<startTime>/proppantBalance.dat, with the
    given header lines (each prefixed "# "). Only the master opens it; the
    other ranks get an empty pointer. postProcessingFile opens any other
    such file (fracturePICFoam's parcel load).

\*---------------------------------------------------------------------------*/

#ifndef proppantBalanceFile_H
#define proppantBalanceFile_H

#include "OFstream.H"
#include "Time.H"

namespace Foam
{

//- postProcessing/<name>/<startTime>/<name>.dat with the header lines,
//  on the master (an empty pointer on the other ranks)
autoPtr<OFstream> postProcessingFile
(
    const Time& runTime,
    const word& name,
    const wordList& columns,
    const string& units
);

//- The proppant balance file: postProcessingFile "proppantBalance"
autoPtr<OFstream> proppantBalanceFile
(
    const Time& runTime,
    const wordList& columns,
    const string& units
);

} // End namespace Foam

#endif
