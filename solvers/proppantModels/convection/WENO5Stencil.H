/*---------------------------------------------------------------------------*\
    proppant-harness: the stencils of the WENO5 face interpolation.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::WENO5Stencil

Description
    The upwind stencils of the WENO5 face interpolation, built once per mesh
    and cached on it (a TopologicalMeshObject: rebuilt only if the topology
    changes).

    For a face with owner P and neighbour N the stencil along the face normal
    is  P-2  P-1  P | N  N+1  N+2,  found on hexahedral cells by walking
    through opposite faces: P-1 is the cell behind P through the face of P
    opposite to the face, P-2 the cell behind P-1 in the same way, N+1 and N+2
    likewise beyond N. The walk continues through cyclic (periodic) patches
    and stops at any other boundary (label -1: the scheme then falls back to
    WENO3 or upwind). Cyclic patch faces get stencils too (P = the patch's
    cell, N = the cell on the neighbour patch), so that a periodic domain has
    no seam.

    Decomposed runs: the walk continues across processor patches, so that a
    decomposed mesh has exactly the serial stencils. Each processor face
    carries the chain of up to three cells its side sees inward from the
    face (built in three swaps of the boundary faces, each level reading the
    neighbour's previous one, so a chain may cross several thin
    subdomains); stencil cells are global cell labels until a mapDistribute
    turns the remote ones into a halo after the local cells (OpenFOAM's
    compact numbering). withHalo() gives a cell field with that halo;
    processor patch faces get stencils like cyclic faces.

    Not supported, with a FatalError (never a silent degradation):
    non-cyclic, non-processor coupled patches (e.g. cyclicAMI) and
    non-hexahedral cells.

SourceFiles
    WENO5Stencil.C

\*---------------------------------------------------------------------------*/

#ifndef WENO5Stencil_H
#define WENO5Stencil_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "FixedList.H"
#include "globalIndex.H"
#include "mapDistribute.H"

namespace Foam
{

class WENO5Stencil
:
    public MeshObject<fvMesh, TopologicalMeshObject, WENO5Stencil>
{
public:

    //- P-2, P-1, N+1, N+2 of one face (-1: no such cell); cells in the
    //  compact numbering of withHalo()
    typedef FixedList<label, 4> faceStencil;

private:

    //- Depth of the chains a processor face carries (N, N+1, N+2)
    static const label depth = 3;

    //- Global cell numbering (the walk's labels before compacting)
    const globalIndex cells_;

    //- For each level k < depth and boundary face: the global label of the
    //  k-th cell inward from the face on the other side of a processor
    //  patch (-1 elsewhere)
    FixedList<labelList, depth> neighbourChain_;

    //- The halo exchange (null in a serial run)
    autoPtr<mapDistribute> halo_;

    //- Stencils of the internal faces
    List<faceStencil> internal_;

    //- Stencils of the faces of cyclic and processor patches (empty list for
    //  the others)
    List<List<faceStencil>> patches_;

    //- Neighbour-side cell N of the faces of cyclic and processor patches
    labelListList patchNeighbourCells_;

    //- Faces with the full five-cell stencil, and in all (all processors)
    label nFull_;
    label nFaces_;

    //- Number of stencil sets built in this process (for tests and logs)
    static label nBuilt_;


    //- The local cell beyond cell c through the face of c opposite to face
    //  f (fNext: the face entered by), -1 at a non-coupled boundary, or -2
    //  when that face is on a processor patch (its label in fProc).
    label across(const label c, const label f, label& fNext, label& fProc)
        const;

    //- The global labels of the n cells beyond cell c (entered through
    //  face f) through opposite faces, -1 past a non-coupled boundary.
    void walk(const label c, const label f, const label n, labelList& out)
        const;

    //- Exchange the chains of the processor faces, level by level.
    void buildNeighbourChains();

public:

    TypeName("WENO5Stencil");

    explicit WENO5Stencil(const fvMesh& mesh);

    virtual ~WENO5Stencil() = default;

    const List<faceStencil>& internal() const { return internal_; }

    const List<faceStencil>& patch(const label patchi) const
    {
        return patches_[patchi];
    }

    const labelList& patchNeighbourCells(const label patchi) const
    {
        return patchNeighbourCells_[patchi];
    }

    //- The cell values followed by the halo's (the field itself in a serial
    //  run); every processor must call it in a parallel run.
    tmp<scalarField> withHalo(const scalarField& cellValues) const;

    //- Number of halo cells (0 in a serial run)
    label nHalo() const;

    static label nBuilt() { return nBuilt_; }
};

} // End namespace Foam

#endif
