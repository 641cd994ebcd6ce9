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

    Not supported, with a FatalError (never a silent degradation):
    decomposed runs (processor patches, or any parallel run), non-cyclic
    coupled patches (e.g. cyclicAMI) and non-hexahedral cells.

SourceFiles
    WENO5Stencil.C

\*---------------------------------------------------------------------------*/

#ifndef WENO5Stencil_H
#define WENO5Stencil_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "FixedList.H"

namespace Foam
{

class WENO5Stencil
:
    public MeshObject<fvMesh, TopologicalMeshObject, WENO5Stencil>
{
public:

    //- P-2, P-1, N+1, N+2 of one face (-1: no such cell)
    typedef FixedList<label, 4> faceStencil;

private:

    //- Stencils of the internal faces
    List<faceStencil> internal_;

    //- Stencils of the faces of cyclic patches (empty list for others)
    List<List<faceStencil>> patches_;

    //- Neighbour-side cell N of the faces of cyclic patches
    labelListList patchNeighbourCells_;

    //- Faces with the full five-cell stencil, and in all
    label nFull_;
    label nFaces_;

    //- Number of stencil sets built in this process (for tests and logs)
    static label nBuilt_;


    //- The cell beyond cell c through the face of c opposite to face f,
    //  or -1 at a non-coupled boundary; fNext: the face entered by.
    label across(const label c, const label f, label& fNext) const;

    //- The two cells beyond cell c through the faces opposite to f.
    void walk(const label c, const label f, label& c1, label& c2) const;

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

    static label nBuilt() { return nBuilt_; }
};

} // End namespace Foam

#endif
