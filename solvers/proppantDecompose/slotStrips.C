/*---------------------------------------------------------------------------*\
    proppant-harness: strips across x, dealt out in turn (see slotStrips.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slotStrips.H"
#include "addToRunTimeSelectionTable.H"
#include "SortableList.H"
#include "DynamicList.H"
#include "ListListOps.H"
#include "SubList.H"

namespace Foam
{
    defineTypeNameAndDebug(slotStrips, 0);
    addToRunTimeSelectionTable(decompositionMethod, slotStrips, dictionary);
    addToRunTimeSelectionTable
    (
        decompositionMethod, slotStrips, dictionaryRegion
    );
}


namespace
{

Foam::label readStripsPerRank(const Foam::dictionary& coeffs)
{
    const Foam::label n = coeffs.lookupOrDefault<Foam::label>("stripsPerRank", 1);
    if (n < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "slotStrips: stripsPerRank must be a whole number >= 1, got "
            << n << Foam::exit(Foam::FatalIOError);
    }
    return n;
}

} // End anonymous namespace


void Foam::slotStrips::readExpectedLoad(const dictionary& coeffs)
{
    loadWall_ = -1;
    loadPeak_ = 0;
    loadLength_ = 1;
    const dictionary* load = coeffs.findDict("expectedLoad");
    if (!load)
    {
        return;
    }
    const word wall(load->get<word>("wall"));
    if (wall != "left" && wall != "right")
    {
        FatalIOErrorInFunction(*load)
            << "slotStrips: expectedLoad's wall must be left or right, got "
            << wall << exit(FatalIOError);
    }
    loadWall_ = wall == "left" ? 0 : 1;
    loadPeak_ = load->get<scalar>("peak");
    loadLength_ = load->get<scalar>("length");
    if (!(loadPeak_ >= 0) || !(loadLength_ > 0))
    {
        FatalIOErrorInFunction(*load)
            << "slotStrips: expectedLoad needs peak >= 0 and length > 0 [m], "
            << "got peak " << loadPeak_ << " and length " << loadLength_
            << exit(FatalIOError);
    }
}


Foam::slotStrips::slotStrips(const dictionary& decompDict)
:
    decompositionMethod(decompDict),
    stripsPerRank_(readStripsPerRank(findCoeffsDict(typeName + "Coeffs")))
{
    readExpectedLoad(findCoeffsDict(typeName + "Coeffs"));
}


Foam::slotStrips::slotStrips
(
    const dictionary& decompDict,
    const word& regionName
)
:
    decompositionMethod(decompDict, regionName),
    stripsPerRank_(readStripsPerRank(findCoeffsDict(typeName + "Coeffs")))
{
    readExpectedLoad(findCoeffsDict(typeName + "Coeffs"));
}


Foam::labelList Foam::slotStrips::decompose
(
    const pointField& points,
    const scalarField& pointWeights
) const
{
    if (!Pstream::parRun())
    {
        return stripRanks(points.component(vector::X), pointWeights);
    }

    // In parallel (redistributePar) each rank holds some of the cells: every
    // rank gathers all of them, splits the whole slot as decomposePar would,
    // and keeps its own cells' ranks.
    const bool weighted = returnReduce
    (
        pointWeights.size() == points.size() && points.size() > 0,
        orOp<bool>()
    );
    List<scalarField> xs(Pstream::nProcs());
    List<scalarField> ws(Pstream::nProcs());
    xs[Pstream::myProcNo()] = points.component(vector::X);
    ws[Pstream::myProcNo()] =
        weighted ? pointWeights : scalarField(points.size(), 1.0);
    Pstream::gatherList(xs);
    Pstream::scatterList(xs);
    Pstream::gatherList(ws);
    Pstream::scatterList(ws);

    const labelList all
    (
        stripRanks
        (
            ListListOps::combine<scalarField>(xs, accessOp<scalarField>()),
            weighted
          ? ListListOps::combine<scalarField>(ws, accessOp<scalarField>())
          : scalarField()
        )
    );
    label offset = 0;
    for (label proci = 0; proci < Pstream::myProcNo(); ++proci)
    {
        offset += xs[proci].size();
    }
    return labelList(SubList<label>(all, points.size(), offset));
}


Foam::labelList Foam::slotStrips::stripRanks
(
    const scalarField& x,
    const scalarField& pointWeights
) const
{
    const label nPoints = x.size();
    const bool given = pointWeights.size() == nPoints && nPoints > 0;

    // The points in order of x; a column (points with the same x, to a
    // millionth of the span) never straddles two strips.
    SortableList<scalar> sorted(x);
    const labelList& order = sorted.indices();
    const scalar span = nPoints ? sorted.last() - sorted.first() : 0;
    const scalar sameColumn = 1e-6*max(span, VSMALL);

    // Each point's weight: the weightField's, or else the expected load's
    // (a measured load, e.g. rebalanceParDict's parcelLoad, supersedes it)
    scalarField weights(given ? pointWeights : scalarField(nPoints, 1.0));
    if (!given && loadWall_ >= 0 && nPoints)
    {
        const scalar wallX = loadWall_ == 0 ? sorted.first() : sorted.last();
        forAll(x, i)
        {
            weights[i] *= 1 + loadPeak_*std::exp(-mag(x[i] - wallX)/loadLength_);
        }
    }

    // A negative (or NaN) weight would pull a cut across the heavy columns
    scalar total = 0;
    label nBad = 0;
    scalar lowest = GREAT;
    forAll(x, i)
    {
        const scalar w = weights[i];
        if (!(w >= 0))
        {
            ++nBad;
            lowest = min(lowest, w);
        }
        total += w;
    }
    if (nBad)
    {
        FatalErrorInFunction
            << "slotStrips: the weightField of decomposeParDict has " << nBad
            << " cells below 0 or not a number (lowest " << lowest
            << "); cell weights must be >= 0" << exit(FatalError);
    }
    if (given && total <= 0)
    {
        FatalErrorInFunction
            << "slotStrips: the cell weights sum to " << total
            << " (they must be > 0)" << exit(FatalError);
    }

    // The columns: [starts[c], starts[c+1]) in sorted order
    DynamicList<label> starts(nPoints/8 + 2);
    for (label k = 0; k < nPoints; ++k)
    {
        if (k == 0 || sorted[k] - sorted[starts.last()] > sameColumn)
        {
            starts.append(k);
        }
    }
    const label nColumns = starts.size();
    starts.append(nPoints);
    if (nColumns < nDomains_)
    {
        FatalErrorInFunction
            << "slotStrips: " << nDomains_ << " ranks but only " << nColumns
            << " columns of cells; use at most " << nColumns << " ranks"
            << exit(FatalError);
    }

    // At most one strip per column: a finer split would leave ranks empty
    const label nStrips = min(nDomains_*stripsPerRank_, nColumns);
    if (nStrips < nDomains_*stripsPerRank_)
    {
        Info<< "slotStrips: " << nColumns << " columns for " << nDomains_
            << " ranks x " << stripsPerRank_ << " strips: " << nStrips
            << " strips of one column" << endl;
    }

    // Strip k belongs to rank k % nDomains_, in round k / nDomains_. A strip
    // takes columns while the middle of the next one stays within its goal:
    // before the last round, the rank's share of the rounds so far less what
    // the rank holds (so that a rank that got a heavy column takes less
    // later); in the last round, what the rank still lacks of its share,
    // scaled so that the round's strips share what is left (so that the last
    // strip does not take what every rank's rounding left over). Cuts at
    // equal weights dealt out in turn let the rounding of the strips' widths
    // repeat with the rank count: 30, 40 and 30 of 100 equal columns for 3
    // ranks of 10 strips, 10 and 5 for 16 ranks of 5, and some ranks none at
    // all with graded weights and many ranks. Every strip holds at least one
    // column, and leaves one for each strip after it. The walk starts at the
    // expected load's wall, so that strips from the right wall mirror those
    // from the left.
    const scalar share = total/nStrips;
    const scalar rankShare = total/nDomains_;
    const label lastRound = (nStrips - 1)/nDomains_;
    const bool fromRight = !given && loadWall_ == 1;
    scalarList taken(nDomains_, Zero);
    scalar used = 0;
    scalar inStrip = 0;
    label strip = 0;
    auto goalOf = [&](const label k) -> scalar
    {
        if (k/nDomains_ < lastRound)
        {
            return (k/nDomains_ + 1)*share - taken[k % nDomains_];
        }
        scalar lacking = 0;
        for (label later = k; later < nStrips; ++later)
        {
            lacking += max(rankShare - taken[later % nDomains_], scalar(0));
        }
        const scalar left = total - used;
        return lacking > 0
          ? max(rankShare - taken[k % nDomains_], scalar(0))*left/lacking
          : left/(nStrips - k);
    };
    scalar goal = goalOf(0);
    labelList rank(nPoints, 0);
    for (label step = 0; step < nColumns; ++step)
    {
        const label c = fromRight ? nColumns - 1 - step : step;
        scalar column = 0;
        for (label j = starts[c]; j < starts[c + 1]; ++j)
        {
            column += weights[order[j]];
        }
        if
        (
            inStrip > 0 && strip < nStrips - 1
         && (
                inStrip + 0.5*column > goal
             || nColumns - step <= nStrips - 1 - strip
            )
        )
        {
            ++strip;
            inStrip = 0;
            goal = goalOf(strip);
        }
        const label owner = strip % nDomains_;
        for (label j = starts[c]; j < starts[c + 1]; ++j)
        {
            rank[order[j]] = owner;
        }
        taken[owner] += column;
        inStrip += column;
        used += column;
    }
    return rank;
}
