/*---------------------------------------------------------------------------*\
    proppant-harness: the per-mesh data of the cloudInCell averaging (see
    cloudInCellStencil.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cloudInCellStencil.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "emptyPolyPatch.H"
#include "cellModel.H"
#include "syncTools.H"
#include "globalIndex.H"

namespace Foam
{
    defineTypeNameAndDebug(cloudInCellStencil, 0);
}

Foam::label Foam::cloudInCellStencil::nBuilt_ = 0;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cloudInCellStencil::buildDirections()
{
    const fvMesh& mesh = this->mesh_;
    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    const cellList& cells = mesh.cells();
    const faceList& faces = mesh.faces();
    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    const vectorField& C = mesh.cellCentres();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();

    // Which patches can be crossed
    forAll(bm, patchi)
    {
        const polyPatch& pp = bm[patchi];
        if (!pp.coupled() || isA<processorPolyPatch>(pp))
        {
            continue;
        }
        if (!isA<cyclicPolyPatch>(pp))
        {
            FatalErrorInFunction
                << "cloudInCell averaging: coupled patch " << pp.name()
                << " of type " << pp.type() << " is not supported (only"
                << " cyclic and processor patches)" << exit(FatalError);
        }
        if (!refCast<const cyclicPolyPatch>(pp).parallel())
        {
            FatalErrorInFunction
                << "cloudInCell averaging: cyclic patch " << pp.name()
                << " is rotational; only translational cyclics are supported"
                << exit(FatalError);
        }
    }

    // Decomposed: the cell across each processor face, as a global label and
    // its centre (a halo cell once compacted below)
    const label nInternal = mesh.nInternalFaces();
    const globalIndex globalCells(mesh.nCells());
    labelList nbrGlobal(mesh.nFaces() - nInternal, -1);
    pointField nbrCentre;
    if (Pstream::parRun())
    {
        forAll(bm, patchi)
        {
            const polyPatch& pp = bm[patchi];
            if (isA<processorPolyPatch>(pp))
            {
                forAll(pp, i)
                {
                    nbrGlobal[pp.start() + i - nInternal] =
                        globalCells.toGlobal(pp.faceCells()[i]);
                }
            }
        }
        syncTools::swapBoundaryFaceList(mesh, nbrGlobal);
        syncTools::swapBoundaryCellPositions(mesh, C, nbrCentre);
    }
    // Sides across a processor face, to be given their halo cell
    DynamicList<side*> haloSides;
    DynamicList<label> haloCells;

    auto onEmpty = [&](const label facei)
    {
        return
            !mesh.isInternalFace(facei)
         && isA<emptyPolyPatch>(bm[bm.whichPatch(facei)]);
    };

    // One side: the face of cell c, the cell across it and the distances
    auto makeSide = [&](const label c, const label f, side& s)
    {
        vector n(Sf[f]/mag(Sf[f]));
        if (mesh.isInternalFace(f) && own[f] != c)
        {
            n = -n;
        }
        const scalar toFace = (Cf[f] - C[c]) & n;
        label across = -1;
        scalar beyond = toFace;
        if (mesh.isInternalFace(f))
        {
            across = own[f] == c ? nei[f] : own[f];
            beyond = (C[across] - Cf[f]) & n;
        }
        else
        {
            const polyPatch& pp = bm[bm.whichPatch(f)];
            if (isA<cyclicPolyPatch>(pp))
            {
                const label h =
                    refCast<const cyclicPolyPatch>(pp).transformGlobalFace(f);
                across = own[h];
                beyond = (Cf[h] - C[across]) & (Sf[h]/mag(Sf[h]));
            }
            else if (isA<processorPolyPatch>(pp) && Pstream::parRun())
            {
                // the cell across on the neighbour rank: a halo cell
                beyond = (nbrCentre[f - nInternal] - Cf[f]) & n;
                haloSides.append(&s);
                haloCells.append(nbrGlobal[f - nInternal]);
            }
            // Walls and other non-coupled patches: none across (the weight
            // is folded back); s.face keeps the face.
        }
        if (!(toFace > 0 && beyond > 0))
        {
            FatalErrorInFunction
                << "cloudInCell averaging: cell " << c << " at " << C[c]
                << ": face " << f << " at " << Cf[f] << " does not lie"
                << " between the centres of the cell and the cell across"
                << exit(FatalError);
        }
        s.face = f;
        s.cell = across;
        s.normal = n;
        s.distance = toFace + beyond;
        s.reach = toFace/s.distance;
    };

    const cellModel& hex = cellModel::ref(cellModel::HEX);
    const cellShapeList& shapes = mesh.cellShapes();

    nDirections_.setSize(mesh.nCells());
    directions_.setSize(mesh.nCells());
    forAll(cells, c)
    {
        if (shapes[c].model() != hex)
        {
            FatalErrorInFunction
                << "cloudInCell averaging needs hexahedral cells: cell " << c
                << " at " << C[c] << " is a " << shapes[c].model().name()
                << exit(FatalError);
        }
        const cell& cFaces = cells[c];
        FixedList<label, 6> paired(-1);
        label nPaired = 0;
        label nD = 0;
        forAll(cFaces, i)
        {
            const label f = cFaces[i];
            if (paired.found(f))
            {
                continue;
            }
            const label g = cFaces.opposingFaceLabel(f, faces);
            if (g < 0 || nPaired > 4)
            {
                FatalErrorInFunction
                    << "cloudInCell averaging needs hexahedral cells: cell "
                    << c << " at " << C[c] << " has no face opposite to face "
                    << f << exit(FatalError);
            }
            paired[nPaired++] = f;
            paired[nPaired++] = g;
            if (onEmpty(f) || onEmpty(g))
            {
                continue;
            }
            direction& dir = directions_[c][nD++];
            makeSide(c, f, dir[0]);
            makeSide(c, g, dir[1]);
        }
        nDirections_[c] = nD;
    }

    // Global labels -> halo cells numbered after the local ones
    if (Pstream::parRun())
    {
        labelList elements(haloCells);
        List<Map<label>> compactMap;
        halo_.reset(new mapDistribute(globalCells, elements, compactMap));
        forAll(haloSides, i)
        {
            haloSides[i]->cell = elements[i];
        }
    }
}


const Foam::cloudInCellStencil::side* Foam::cloudInCellStencil::matchingSide
(
    const label c,
    const vector& n
) const
{
    const side* best = nullptr;
    scalar bestDot = 0.5;  // within 60 degrees, or none
    for (label d = 0; d < nDirections_[c]; ++d)
    {
        for (const side& s : directions_[c][d])
        {
            const scalar dot = s.normal & n;
            if (dot > bestDot)
            {
                bestDot = dot;
                best = &s;
            }
        }
    }
    return best;
}


void Foam::cloudInCellStencil::buildTargets()
{
    const label nCells = this->mesh_.nCells();
    targets_.setSize(nCells);
    for (label c = 0; c < nCells; ++c)
    {
        const label nD = nDirections_[c];
        const label nBox = 1 << nD;
        for (label sides = 0; sides < nBox; ++sides)
        {
            // The box cells: S stepped from the box cell S less one direction
            // d, through the side of that cell matching c's side in d
            label box[maxBox];
            box[0] = c;
            for (label S = 1; S < nBox; ++S)
            {
                box[S] = -1;
                for (label d = 0; d < nD && box[S] < 0; ++d)
                {
                    if (!((S >> d) & 1))
                    {
                        continue;
                    }
                    const label from = box[S & ~(1 << d)];
                    const side& own = directions_[c][d][(sides >> d) & 1];
                    if (from == c)
                    {
                        box[S] = own.cell;
                    }
                    else if (from >= 0 && from < nCells)
                    {
                        // (a halo cell has no sides here: its box cells are
                        // reached through the other direction)
                        const side* s = matchingSide(from, own.normal);
                        box[S] = s ? s->cell : -1;
                    }
                }
            }

            // A missing box cell gives its weight to one it would have been
            // reached from (one that exists, if there is one), down to c
            FixedList<label, maxBox>& target = targets_[c][sides];
            target = -1;
            target[0] = c;
            for (label S = 1; S < nBox; ++S)
            {
                if (box[S] >= 0)
                {
                    target[S] = box[S];
                    continue;
                }
                label drop = -1;
                for (label d = 0; d < nD; ++d)
                {
                    if ((S >> d) & 1)
                    {
                        if (drop < 0)
                        {
                            drop = d;
                        }
                        if (box[S & ~(1 << d)] >= 0)
                        {
                            drop = d;
                            break;
                        }
                    }
                }
                target[S] = target[S & ~(1 << drop)];
            }
        }
    }
}


void Foam::cloudInCellStencil::build()
{
    buildDirections();
    buildTargets();

    const fvMesh& mesh = this->mesh_;
    label nSides = 0;
    label nClosed = 0;
    forAll(nDirections_, c)
    {
        for (label d = 0; d < nDirections_[c]; ++d)
        {
            for (const side& s : directions_[c][d])
            {
                ++nSides;
                if (s.cell < 0)
                {
                    ++nClosed;
                }
            }
        }
    }
    ++nBuilt_;
    Info<< "cloudInCell: built the averaging stencils once for "
        << returnReduce(mesh.nCells(), sumOp<label>()) << " cells ("
        << returnReduce(nSides, sumOp<label>()) << " cell sides, "
        << returnReduce(nClosed, sumOp<label>())
        << " with no cell across: their weight folds back";
    Info<< "; halo cells across processor patches: "
        << returnReduce(nHalo(), sumOp<label>())
        << "); stencil sets built: " << nBuilt_ << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudInCellStencil::cloudInCellStencil(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::MoveableMeshObject, cloudInCellStencil>(mesh)
{
    build();
}


// ************************************************************************* //


Foam::label Foam::cloudInCellStencil::nHalo() const
{
    return halo_.valid() ? halo_().constructSize() - mesh_.nCells() : 0;
}
