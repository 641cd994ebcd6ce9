/*---------------------------------------------------------------------------*\
    proppant-harness: the per-mesh data of the cloudInCell averaging.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cloudInCellStencil

Description
    What the cloud-in-cell averaging (CloudInCell.H) needs of the mesh, built
    once per mesh and cached on it (a MoveableMeshObject: rebuilt when the
    points move), so that depositing a parcel costs a few multiplications.

    For every cell, its mesh directions: the pairs of opposite faces of the
    hexahedron, without the pairs on empty patches (the front and back of a
    one-cell-thick 2D mesh). Each direction has two sides, one per face,
    with
        face       the cell's face on that side,
        cell       the cell across it (-1: none),
        normal     the face's unit normal, out of the cell,
        distance   L, the distance from the cell centre C to the centre of
                   the cell across, along the normal (at a wall: twice the
                   distance to the face),
        reach      (C_f - C).n / L, where the face lies between the two
                   centres (1/2 on a uniform mesh): the largest offset t.
    The cell across is found through internal faces and through cyclic
    patches (the neighbour patch's cell; translational cyclics only); at
    walls and every other non-coupled boundary there is none.

    A parcel at x in cell c is offset towards one side in each direction d
    (the side whose normal has the larger (x - C).n), by
        t_d = clip((x - C).n / L, 0, reach)
    of the way to the centre across. With nD directions the parcel's box has
    2^nD cells: c, its neighbour across the chosen side in each direction,
    and the diagonal neighbours, each found by walking from a box cell with
    one step less through its side whose normal matches the direction's.
    Box cell S (the set of directions stepped) takes the weight
        prod_{d in S} t_d  prod_{d not in S} (1 - t_d),
    which sum to 1 (multilinear cloud-in-cell). A box cell that does not
    exist (a wall, any non-coupled boundary) gives its
    weight to the box cell it would have been reached from (the same set
    with one direction fewer, one that exists where there is a choice), down
    to c itself, so that nothing is lost. Per cell and per choice of sides
    the receiving cells are precomputed (targets).

    Time continuity: at a face between cells P and N the offset from either
    side is the face's reach, so the weights P and N receive are the same
    whether the parcel is counted in P or in N; at the plane through a
    centre both sides give t = 0. (On a uniform mesh reach = 1/2, the usual
    [0, 1/2] clip; taking the face's own position keeps the weights
    continuous on graded meshes too.)

    Processor patches: the cell across a processor face is a halo cell,
    numbered after the local cells (a mapDistribute of OpenFOAM's compact
    numbering, from the neighbour's global cell labels and centres swapped
    over the boundary faces); CloudInCell deposits into the halo and sends
    the sums to their owners, and reads the halo back for interpolation. A
    diagonal box cell beyond a halo cell is reached through the other
    direction (the local transverse neighbour's own processor side), so a
    decomposition whose processor faces all face one way (slotStrips:
    strips across x) has every box cell; where both paths cross processor
    faces (the corner of a 2D split) the diagonal's weight folds back.

    Not supported, with a FatalError: non-hexahedral cells (the message
    names the cell), non-cyclic coupled patches (cyclicAMI ...), rotational
    cyclics.

SourceFiles
    cloudInCellStencil.C

\*---------------------------------------------------------------------------*/

#ifndef cloudInCellStencil_H
#define cloudInCellStencil_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "FixedList.H"
#include "mapDistribute.H"

namespace Foam
{

class cloudInCellStencil
:
    public MeshObject<fvMesh, MoveableMeshObject, cloudInCellStencil>
{
public:

    //- At most three directions, so at most eight cells per parcel
    static const label maxDirections = 3;
    static const label maxBox = 8;

    //- One side of a cell in one direction
    struct side
    {
        label face;
        label cell;
        vector normal;
        scalar distance;
        scalar reach;
    };

    //- The two sides of a cell in one direction
    typedef FixedList<side, 2> direction;

    //- The cells of a parcel's box and their weights: box cell S (bit d set:
    //  stepped in direction d) is cells[S]; n = 2^nD entries are used. A
    //  cell may appear more than once (folded-back weights).
    struct weights
    {
        label n;
        label cells[maxBox];
        scalar w[maxBox];
    };

private:

    //- Number of directions of each cell (0 to 3)
    labelList nDirections_;

    //- The directions of each cell (the first nDirections_ entries)
    List<FixedList<direction, maxDirections>> directions_;

    //- Per cell, per choice of sides (bit d set: side 1 in direction d), the
    //  cell that receives the weight of each box cell, fold-back included
    List<FixedList<FixedList<label, maxBox>, maxBox>> targets_;

    //- The halo exchange of a decomposed run (null in a serial run)
    autoPtr<mapDistribute> halo_;

    //- Number of stencil sets built in this process (for logs and tests)
    static label nBuilt_;


    // Private Member Functions

        //- All sides of all cells
        void buildDirections();

        //- The side of cell c whose normal matches n best, or nullptr
        const side* matchingSide(const label c, const vector& n) const;

        //- The receiving cells of every box of every cell
        void buildTargets();

        void build();


public:

    TypeName("cloudInCellStencil");

    explicit cloudInCellStencil(const fvMesh& mesh);

    virtual ~cloudInCellStencil() = default;


    // Access

        label nDirections(const label celli) const
        {
            return nDirections_[celli];
        }

        const direction& dir(const label celli, const label d) const
        {
            return directions_[celli][d];
        }

        static label nBuilt() { return nBuilt_; }

        //- The halo exchange (nullptr in a serial run)
        const mapDistribute* halo() const { return halo_.get(); }

        //- Number of halo cells (0 in a serial run)
        label nHalo() const;


    // Evaluation

        //- The box of a parcel at x in celli and the weights of its cells
        inline void weightsAt
        (
            const label celli,
            const point& x,
            weights& result
        ) const;


    // Mesh changes

        virtual bool movePoints()
        {
            build();
            return true;
        }
};

} // End namespace Foam


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

inline void Foam::cloudInCellStencil::weightsAt
(
    const label celli,
    const point& x,
    weights& result
) const
{
    const label nD = nDirections_[celli];
    const vector dx(x - this->mesh_.cellCentres()[celli]);
    const FixedList<direction, maxDirections>& dirs = directions_[celli];

    scalar t[maxDirections] = {0, 0, 0};
    label sides = 0;
    for (label d = 0; d < nD; ++d)
    {
        const scalar p0 = dx & dirs[d][0].normal;
        const scalar p1 = dx & dirs[d][1].normal;
        const label s = p1 > p0 ? 1 : 0;
        const side& sd = dirs[d][s];
        t[d] = min(max((s ? p1 : p0)/sd.distance, scalar(0)), sd.reach);
        sides |= s << d;
    }

    const FixedList<label, maxBox>& target = targets_[celli][sides];
    result.n = 1 << nD;
    for (label S = 0; S < result.n; ++S)
    {
        scalar w = 1;
        for (label d = 0; d < nD; ++d)
        {
            w *= ((S >> d) & 1) ? t[d] : 1 - t[d];
        }
        result.cells[S] = target[S];
        result.w[S] = w;
    }
}


#endif
