/*---------------------------------------------------------------------------*\
    proppant-harness: cell vectors from face fluxes, with a cached geometry.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::faceToCellReconstruction

Description
    The least-squares cell vector u whose face fluxes u.Sf best match given
    face values phi_f:
        u = M^-1 sum_f (Sf/|Sf|) phi_f,   M = sum_f (Sf/|Sf|) Sf,
    the same as fvc::reconstruct, with M^-1 computed once per mesh.

    Why: both solvers reconstruct a cell velocity from face fluxes up to four
    times a step; fvc::reconstruct builds and inverts M (a tensor field over
    the cells) every time, which was a tenth of fracturePICFoam's run time on
    the paper case. M depends on the geometry only (the meshes do not move),
    so it is a mesh-level cache; the result is identical to the last bit.

SourceFiles
    faceToCellReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef faceToCellReconstruction_H
#define faceToCellReconstruction_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class faceToCellReconstruction
:
    public MeshObject<fvMesh, GeometricMeshObject, faceToCellReconstruction>
{
    //- The unit face normals Sf/|Sf|
    surfaceVectorField faceNormal_;

    //- M^-1 of every cell
    volTensorField inverseMetric_;


public:

    TypeName("faceToCellReconstruction");

    explicit faceToCellReconstruction(const fvMesh& mesh);

    virtual ~faceToCellReconstruction() = default;

    //- The cell vectors of the face values phi (extrapolated at the patches)
    tmp<volVectorField> operator()(const surfaceScalarField& phi) const;

    tmp<volVectorField> operator()(const tmp<surfaceScalarField>& tphi) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
