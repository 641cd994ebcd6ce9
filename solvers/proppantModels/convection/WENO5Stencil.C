/*---------------------------------------------------------------------------*\
    proppant-harness: upwind stencils of the WENO5 scheme, built once per mesh
    (serial or decomposed; see WENO5Stencil.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WENO5Stencil.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "syncTools.H"
#include "cellModel.H"
#include <functional>

namespace Foam
{
    defineTypeNameAndDebug(WENO5Stencil, 0);
}

Foam::label Foam::WENO5Stencil::nBuilt_ = 0;


Foam::label Foam::WENO5Stencil::across
(
    const label c,
    const label f,
    label& fNext,
    label& fProc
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
        fProc = g;
        return -2;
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
            << " is not supported (only cyclic and processor)"
            << exit(FatalError);
    }
    return -1;
}


void Foam::WENO5Stencil::walk
(
    const label c,
    const label f,
    const label n,
    labelList& out
) const
{
    out.setSize(n);
    out = -1;
    label cell = c;
    label face = f;
    for (label k = 0; k < n; ++k)
    {
        label fNext = -1;
        label fProc = -1;
        const label next = across(cell, face, fNext, fProc);
        if (next == -2)
        {
            // The rest of the walk is the other side's chain inward from
            // the processor face.
            const label b = fProc - this->mesh_.nInternalFaces();
            for (label j = k; j < n; ++j)
            {
                out[j] = neighbourChain_[j - k][b];
            }
            return;
        }
        if (next < 0)
        {
            return;
        }
        out[k] = cells_.toGlobal(next);
        cell = next;
        face = fNext;
    }
}


void Foam::WENO5Stencil::buildNeighbourChains()
{
    const fvMesh& mesh = this->mesh_;
    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    const label nBoundary = mesh.nFaces() - mesh.nInternalFaces();
    for (label k = 0; k < depth; ++k)
    {
        neighbourChain_[k].setSize(nBoundary);
        neighbourChain_[k] = -1;
    }

    // Level k of this side's chain reads the other side's levels below k
    // (a walk that crosses another processor face continues on its chain),
    // so the levels are built and swapped in order.
    labelList walked;
    for (label k = 0; k < depth; ++k)
    {
        labelList own(nBoundary, -1);
        forAll(bm, patchi)
        {
            const polyPatch& pp = bm[patchi];
            if (!isA<processorPolyPatch>(pp))
            {
                continue;
            }
            const labelUList& faceCells = pp.faceCells();
            forAll(pp, i)
            {
                const label facei = pp.start() + i;
                if (k == 0)
                {
                    own[facei - mesh.nInternalFaces()] =
                        cells_.toGlobal(faceCells[i]);
                }
                else
                {
                    walk(faceCells[i], facei, k, walked);
                    own[facei - mesh.nInternalFaces()] = walked[k - 1];
                }
            }
        }
        syncTools::swapBoundaryFaceList(mesh, own);
        neighbourChain_[k].transfer(own);
    }
}


Foam::WENO5Stencil::WENO5Stencil(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, WENO5Stencil>(mesh),
    cells_(mesh.nCells()),
    internal_(mesh.nInternalFaces()),
    patches_(mesh.boundary().size()),
    patchNeighbourCells_(mesh.boundary().size()),
    nFull_(0),
    nFaces_(0)
{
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

    buildNeighbourChains();

    // Every stencil cell as a global label, then compacted in one go.
    auto count = [&](const faceStencil& s)
    {
        ++nFaces_;
        if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0 && s[3] >= 0) { ++nFull_; }
    };
    labelList back;
    labelList ahead;
    auto fill = [&]
    (
        faceStencil& s,
        const label P, const label facePf,
        const label N, const label faceNf
    )
    {
        walk(P, facePf, 2, back);
        s[1] = back[0];
        s[0] = back[1];
        walk(N, faceNf, 2, ahead);
        s[2] = ahead[0];
        s[3] = ahead[1];
    };

    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    forAll(internal_, facei)
    {
        fill(internal_[facei], own[facei], facei, nei[facei], facei);
    }

    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    forAll(bm, patchi)
    {
        const polyPatch& pp = bm[patchi];
        const bool processor = isA<processorPolyPatch>(pp);
        if (!processor && !isA<cyclicPolyPatch>(pp))
        {
            continue;
        }
        const labelUList& faceCells = pp.faceCells();
        List<faceStencil>& stencils = patches_[patchi];
        labelList& nbrCells = patchNeighbourCells_[patchi];
        stencils.setSize(pp.size());
        nbrCells.setSize(pp.size());
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            faceStencil& s = stencils[i];
            if (processor)
            {
                // N, N+1, N+2: the other side's chain inward from the face
                const label b = facei - mesh.nInternalFaces();
                walk(faceCells[i], facei, 2, back);
                s[1] = back[0];
                s[0] = back[1];
                nbrCells[i] = neighbourChain_[0][b];
                s[2] = neighbourChain_[1][b];
                s[3] = neighbourChain_[2][b];
            }
            else
            {
                const cyclicPolyPatch& cp = refCast<const cyclicPolyPatch>(pp);
                const label nbrFace = cp.transformGlobalFace(facei);
                const label N = own[nbrFace];
                nbrCells[i] = cells_.toGlobal(N);
                fill(s, faceCells[i], facei, N, nbrFace);
            }
        }
    }

    // Global labels -> compact: local cells keep their label, remote ones
    // are numbered after them in the order mapDistribute chooses.
    label nEntries = 4*internal_.size();
    forAll(patches_, patchi)
    {
        nEntries += 5*patches_[patchi].size();
    }
    labelList entries(nEntries);
    label n = 0;
    auto each = [&](const std::function<void(label&)>& action)
    {
        n = 0;
        forAll(internal_, facei)
        {
            for (label& c : internal_[facei]) { action(c); }
        }
        forAll(patches_, patchi)
        {
            forAll(patches_[patchi], i)
            {
                for (label& c : patches_[patchi][i]) { action(c); }
                action(patchNeighbourCells_[patchi][i]);
            }
        }
    };
    each([&](label& c) { entries[n++] = c; });
    if (Pstream::parRun())
    {
        List<Map<label>> compactMap;
        halo_.reset(new mapDistribute(cells_, entries, compactMap));
    }
    each([&](label& c) { c = entries[n++]; });

    forAll(internal_, facei) { count(internal_[facei]); }
    forAll(patches_, patchi)
    {
        forAll(patches_[patchi], i) { count(patches_[patchi][i]); }
    }
    reduce(nFaces_, sumOp<label>());
    reduce(nFull_, sumOp<label>());

    ++nBuilt_;
    Info<< "WENO5: built the upwind stencils once for " << nFaces_
        << " faces (" << nFull_ << " with the full five-cell stencil, the"
        << " others fall back to WENO3/upwind; processor faces counted from"
        << " both sides); halo cells: "
        << returnReduce(nHalo(), sumOp<label>())
        << "; stencil sets built: " << nBuilt_ << endl;
}


Foam::label Foam::WENO5Stencil::nHalo() const
{
    return halo_.valid() ? halo_().constructSize() - mesh_.nCells() : 0;
}


Foam::tmp<Foam::scalarField>
Foam::WENO5Stencil::withHalo(const scalarField& cellValues) const
{
    if (!halo_.valid())
    {
        return tmp<scalarField>(cellValues);
    }
    tmp<scalarField> textended(new scalarField(cellValues));
    halo_().distribute(textended.ref());
    return textended;
}
