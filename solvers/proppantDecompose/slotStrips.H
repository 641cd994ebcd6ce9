/*---------------------------------------------------------------------------*\
    proppant-harness: a decomposition of the slot into strips across x.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::slotStrips

Description
    Splits the slot into nDomains x stripsPerRank strips across x (whole
    columns of cells each) and deals them out to the ranks in turn: strip s
    goes to rank s mod nDomains. The strips are cut so that each rank ends
    with an equal share of the cells, or of the cell weights when
    decomposePar is given a weightField, to about one column's: each strip
    makes up its rank's share of the rounds so far, the last round splits
    what is left equally.

    Why: one strip per rank (stripsPerRank 1, the same as simple (N 1 1))
    suits the concentration method, whose cost is its cells. MP-PIC's cost
    is mostly its parcels, and they move: all enter at the inlet, run along
    the bottom and pile into a bank, so a contiguous split leaves one rank
    holding every parcel for the first seconds (measured on the paper case:
    the busiest rank held 2.0 x the mean at 1 s with simple (2 1 1), 1.12 x
    with 20 interleaved strips of 10 columns). Several strips per rank share
    the inlet, the current and the bank between the ranks at every time,
    without predicting where the parcels go; the price is more processor
    faces (one column of faces per strip boundary).

    Before a run has a load to measure, the parcels' expected one: they enter
    through one side wall and spread from it, so with expectedLoad each cell
    weighs 1 + peak exp(-d/length), d its distance from that wall, unless
    decomposePar is given a weightField: a measured load (rebalanceParDict's
    parcelLoad) supersedes the expected one. The harness writes peak and
    length from the case (harness/case/decomposition.py): the parcels a cell
    beside the wall holds on average over the run (times
    rebalanceParcelWeight), and half the distance the injected slurry travels
    in it. Strips of equal weight are then narrow where the parcels are, and
    fewer strips (fewer processor faces) share them (paper case, 200 x 50, 2
    ranks, 2 s: parcel imbalance weighted by the parcels 1.12 with 10 strips
    a rank of equal cells and 950 processor faces, 1.08 with 5 graded ones
    and 450).

Usage (system/decomposeParDict; the library is in controlDict's libs)
    method      slotStrips;
    coeffs
    {
        stripsPerRank   4;
        expectedLoad                    // optional
        {
            wall        left;           // left (x = min) or right (x = max)
            peak        10;             // extra weight of a cell at the wall
            length      0.2;            // [m] decay length of that weight
        }
    }
    It is parallel-aware: redistributePar -parallel, with a weightField in
    decomposeParDict (e.g. the parcels' load), re-splits a decomposed case
    into strips of equal weight.

SourceFiles
    slotStrips.C

\*---------------------------------------------------------------------------*/

#ifndef slotStrips_H
#define slotStrips_H

#include "decompositionMethod.H"

namespace Foam
{

class slotStrips
:
    public decompositionMethod
{
    //- Strips each rank gets (interleaved)
    label stripsPerRank_;

    //- expectedLoad: the parcels' wall (-1: none, 0: left, 1: right), the
    //  extra weight at it and its decay length
    label loadWall_;
    scalar loadPeak_;
    scalar loadLength_;

    //- Read expectedLoad from the coefficients, if there
    void readExpectedLoad(const dictionary& coeffs);

    //- The rank of each of all the slot's cells, from their x and weights
    labelList stripRanks
    (
        const scalarField& x,
        const scalarField& pointWeights
    ) const;

public:

    TypeName("slotStrips");

    explicit slotStrips(const dictionary& decompDict);

    slotStrips(const dictionary& decompDict, const word& regionName);

    virtual ~slotStrips() = default;

    //- In parallel (redistributePar) every rank sees all cells' x and
    //  weights, so the strips are the whole slot's
    virtual bool parallelAware() const
    {
        return true;
    }

    //- The rank of every point (cell centre) from its x and weight
    virtual labelList decompose
    (
        const pointField& points,
        const scalarField& pointWeights
    ) const;

    virtual labelList decompose(const pointField& points) const
    {
        return decompose(points, scalarField());
    }

    virtual labelList decompose
    (
        const polyMesh& mesh,
        const pointField& points,
        const scalarField& pointWeights
    ) const
    {
        return decompose(points, pointWeights);
    }

    virtual labelList decompose
    (
        const labelListList& globalCellCells,
        const pointField& cc,
        const scalarField& cWeights
    ) const
    {
        return decompose(cc, cWeights);
    }

    // Without a weightField, no weights (the base classes' would be ones,
    // which slotStrips could not tell from a given field of ones)

    virtual labelList decompose
    (
        const polyMesh& mesh,
        const pointField& points
    ) const
    {
        return decompose(points, scalarField());
    }

    virtual labelList decompose
    (
        const labelListList& globalCellCells,
        const pointField& cc
    ) const
    {
        return decompose(cc, scalarField());
    }
};

} // End namespace Foam

#endif
