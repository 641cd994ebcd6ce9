/*---------------------------------------------------------------------------*\
    proppant-harness: upwind stencils of the WENO5 scheme, built once per mesh.
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WENO5Stencil.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "cellModel.H"

namespace Foam
{
    defineTypeNameAndDebug(WENO5Stencil, 0);
}

Foam::label Foam::WENO5Stencil::nBuilt_ = 0;


Foam::label Foam::WENO5Stencil::across
(
    const label c,
    const label f,
    label& fNext
) const
{
    const fvMesh& mesh = this->mesh_;
    const label g = mesh.cells()[c].opposingFaceLabel(f, mesh.faces());
    if (g < 0)
    {
        FatalErrorInFunction
            << "WENO5: cell " << c << " at " << mesh.cellCentres()[c]
            << " has no face opposite to face " << f
            << ": WENO5 needs hexahedral cells" << exit(FatalError);
    }
    if (mesh.isInternalFace(g))
    {
        fNext = g;
        return mesh.faceOwner()[g] == c
            ? mesh.faceNeighbour()[g] : mesh.faceOwner()[g];
    }

    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    const polyPatch& pp = bm[bm.whichPatch(g)];
    if (isA<processorPolyPatch>(pp))
    {
        FatalErrorInFunction
            << "WENO5 does not yet support decomposed runs: the stencil of "
            << "cell " << c << " reaches processor patch " << pp.name()
            << ". Run serial, or use a TVD scheme (e.g. vanLeer) in parallel"
            << exit(FatalError);
    }
    if (isA<cyclicPolyPatch>(pp))
    {
        const label h = refCast<const cyclicPolyPatch>(pp).transformGlobalFace(g);
        fNext = h;
        return mesh.faceOwner()[h];
    }
    if (pp.coupled())
    {
        FatalErrorInFunction
            << "WENO5: coupled patch " << pp.name() << " of type " << pp.type()
            << " is not supported (only cyclic)" << exit(FatalError);
    }
    fNext = -1;
    return -1;
}


void Foam::WENO5Stencil::walk
(
    const label c,
    const label f,
    label& c1,
    label& c2
) const
{
    label f1 = -1;
    c1 = across(c, f, f1);
    c2 = -1;
    if (c1 >= 0)
    {
        label f2 = -1;
        c2 = across(c1, f1, f2);
    }
}


Foam::WENO5Stencil::WENO5Stencil(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, WENO5Stencil>(mesh),
    internal_(mesh.nInternalFaces()),
    patches_(mesh.boundary().size()),
    patchNeighbourCells_(mesh.boundary().size()),
    nFull_(0),
    nFaces_(0)
{
    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << "WENO5 does not yet support decomposed runs (parallel run on "
            << Pstream::nProcs() << " processors). Run serial, or use a TVD "
            << "scheme (e.g. vanLeer) in parallel" << exit(FatalError);
    }

    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    forAll(bm, patchi)
    {
        if (isA<processorPolyPatch>(bm[patchi]))
        {
            FatalErrorInFunction
                << "WENO5 does not yet support decomposed runs (processor "
                << "patch " << bm[patchi].name() << ")" << exit(FatalError);
        }
    }

    // Hexahedral cells only: the stencil walks through opposite faces.
    const cellModel& hex = cellModel::ref(cellModel::HEX);
    const cellShapeList& shapes = mesh.cellShapes();
    forAll(shapes, celli)
    {
        if (shapes[celli].model() != hex)
        {
            FatalErrorInFunction
                << "WENO5 needs a hexahedral mesh: cell " << celli << " at "
                << mesh.cellCentres()[celli] << " is a "
                << shapes[celli].model().name() << exit(FatalError);
        }
    }

    auto count = [&](const faceStencil& s)
    {
        ++nFaces_;
        if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0 && s[3] >= 0) { ++nFull_; }
    };

    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    forAll(internal_, facei)
    {
        faceStencil& s = internal_[facei];
        walk(own[facei], facei, s[1], s[0]);
        walk(nei[facei], facei, s[2], s[3]);
        count(s);
    }

    forAll(bm, patchi)
    {
        if (!isA<cyclicPolyPatch>(bm[patchi]))
        {
            continue;
        }
        const cyclicPolyPatch& cp = refCast<const cyclicPolyPatch>(bm[patchi]);
        const labelUList& faceCells = cp.faceCells();
        List<faceStencil>& stencils = patches_[patchi];
        labelList& nbrCells = patchNeighbourCells_[patchi];
        stencils.setSize(cp.size());
        nbrCells.setSize(cp.size());
        forAll(cp, i)
        {
            const label facei = cp.start() + i;
            const label nbrFace = cp.transformGlobalFace(facei);
            nbrCells[i] = own[nbrFace];
            faceStencil& s = stencils[i];
            walk(faceCells[i], facei, s[1], s[0]);
            walk(nbrCells[i], nbrFace, s[2], s[3]);
            count(s);
        }
    }

    ++nBuilt_;
    Info<< "WENO5: built the upwind stencils once for " << nFaces_
        << " faces (" << nFull_ << " with the full five-cell stencil, the"
        << " others fall back to WENO3/upwind); stencil sets built: "
        << nBuilt_ << endl;
}
