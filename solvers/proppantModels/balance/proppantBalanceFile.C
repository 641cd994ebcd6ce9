/*---------------------------------------------------------------------------*\
    proppant-harness: the proppant balance file (see proppantBalanceFile.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "proppantBalanceFile.H"
#include "OSspecific.H"

Foam::autoPtr<Foam::OFstream> Foam::postProcessingFile
(
    const Time& runTime,
    const word& name,
    const wordList& columns,
    const string& units
)
{
    autoPtr<OFstream> file;
    if (!Pstream::master())
    {
        return file;
    }
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/name/runTime.timeName()
    );
    mkDir(dir);
    file.reset(new OFstream(dir/(name + ".dat")));
    file() << "# " << units.c_str() << nl << "#";
    for (const word& c : columns)
    {
        file() << ' ' << c;
    }
    file() << nl;
    file().precision(12);
    return file;
}


Foam::autoPtr<Foam::OFstream> Foam::proppantBalanceFile
(
    const Time& runTime,
    const wordList& columns,
    const string& units
)
{
    return postProcessingFile(runTime, "proppantBalance", columns, units);
}


// ************************************************************************* //
