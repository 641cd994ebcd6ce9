/*---------------------------------------------------------------------------*\
    proppant-harness
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    proppantClosureTable

Description
    Evaluates the C++ closures of libproppantModels over lists of
    concentrations and fluid viscosities and prints one row per pair, with
    17 significant digits, so that tests can hold the C++ closures against
    their Python mirror (harness/closures.py) and against hand-checked numbers.

    proppantClosureTable -dict constant/caseParameters \
        -concentrations '(0 0.1 0.2)' -viscosities '(0.001 0.01 0.1)'

    Columns: C mu viscosity drag(slip=0.01) hinderedSlip packingCutoff
    settlingSpeed kynchFlux tabulatedKynchFlux (SI units; the last three use
    muFluid of the dictionary). With -gapReynolds '(100 3000)': Re and the
    wall friction ratio (wallFrictionLaw of the dictionary) instead. With
    -classConcentrations '((0.05 0.1) (0.2 0.1))' and the dictionary's
    proppantClasses: each row's class concentrations, the classes' slips
    relative to the fluid (root solve), their velocities relative to the
    slurry (the solver's) and the solver's tabulated slips.
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "IOmanip.H"
#include "proppantClosures.H"
#include "kynchSettlingFlux.H"
#include "multiClassSettling.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "Case parameter dictionary");
    argList::addOption("concentrations", "list", "Particle volume fractions");
    argList::addOption("viscosities", "list", "Fluid viscosities [Pa s]");
    argList::addOption("slip", "value", "Slip speed for the drag column [m/s]");
    argList::addOption
    (
        "gapReynolds", "list",
        "Instead: the wall friction ratio at these gap Reynolds numbers"
    );

    argList::addOption
    (
        "classConcentrations", "list",
        "Instead: the proppant classes' slips and velocities at these lists"
        " of class concentrations ((C1 C2 ...) ...)"
    );

    argList args(argc, argv, false, false, false);

    const fileName dictFile(args.get<fileName>("dict"));
    IFstream is(dictFile);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read parameter dictionary " << dictFile
            << exit(FatalError);
    }
    const dictionary dict(is);
    const proppantClosures closures(dict);
    const kynchSettlingFlux kynch(closures);

    if (args.found("classConcentrations"))
    {
        // One row per list of class concentrations: the concentrations, the
        // slips relative to the fluid, the velocities relative to the slurry
        const multiClassSettling classes(closures, dict);
        Info<< setprecision(17)
            << "# C_i... slip_i... velocity_i... tabulatedSlip_i... ("
            << classes.names() << ")" << nl;
        for
        (
            const scalarList& Ci
          : args.get<List<scalarList>>("classConcentrations")
        )
        {
            if (Ci.size() != classes.size())
            {
                FatalErrorInFunction
                    << Ci.size() << " concentrations for "
                    << classes.size() << " classes" << exit(FatalError);
            }
            scalarList v(Ci.size());
            scalarList W(Ci.size());
            scalarList tabulated(Ci.size());
            classes.exactSlips(Ci, v);
            classes.slips(Ci, tabulated);
            classes.velocities(Ci, W);
            for (const scalarList& column : {Ci, v, W, tabulated})
            {
                for (const scalar x : column)
                {
                    Info<< x << ' ';
                }
            }
            Info<< nl;
        }
        return 0;
    }

    if (args.found("gapReynolds"))
    {
        Info<< setprecision(17) << "# Re frictionRatio" << nl;
        for (const scalar Re : args.get<scalarList>("gapReynolds"))
        {
            Info<< Re << ' ' << closures.frictionRatio(Re) << nl;
        }
        return 0;
    }

    const scalarList Cs(args.get<scalarList>("concentrations"));
    const scalarList mus(args.get<scalarList>("viscosities"));
    const scalar slip = args.getOrDefault<scalar>("slip", 0.01);

    Info<< setprecision(17)
        << "# C mu viscosity drag hinderedSlip packingCutoff settlingSpeed"
        << " kynchFlux tabulatedKynchFlux"
        << nl;
    for (const scalar mu : mus)
    {
        for (const scalar C : Cs)
        {
            Info<< C << ' ' << mu << ' '
                << closures.viscosity(C) << ' '
                << closures.drag(slip, C, mu) << ' '
                << closures.hinderedSlip(C, mu) << ' '
                << closures.packingCutoff(C) << ' '
                << closures.settlingSpeed(C) << ' '
                << kynch.exactF(C) << ' ' << kynch.F(C) << nl;
        }
    }
    return 0;
}
