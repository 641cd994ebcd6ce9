/*---------------------------------------------------------------------------*\
    proppant-harness: cell vectors from face fluxes (see
    faceToCellReconstruction.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faceToCellReconstruction.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

namespace Foam
{
    defineTypeNameAndDebug(faceToCellReconstruction, 0);
}


Foam::faceToCellReconstruction::faceToCellReconstruction(const fvMesh& mesh)
:
    MeshObject<fvMesh, GeometricMeshObject, faceToCellReconstruction>(mesh),
    faceNormal_("faceNormal", mesh.Sf()/mesh.magSf()),
    inverseMetric_
    (
        IOobject("reconstructionMetric", mesh.pointsInstance(), mesh),
        inv(fvc::surfaceSum(faceNormal_*mesh.Sf()))
    )
{}


Foam::tmp<Foam::volVectorField>
Foam::faceToCellReconstruction::operator()(const surfaceScalarField& phi) const
{
    tmp<volVectorField> tU
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + phi.name() + ')',
                phi.instance(),
                mesh_
            ),
            inverseMetric_ & fvc::surfaceSum(faceNormal_*phi),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    tU.ref().correctBoundaryConditions();
    return tU;
}


Foam::tmp<Foam::volVectorField>
Foam::faceToCellReconstruction::operator()
(
    const tmp<surfaceScalarField>& tphi
) const
{
    tmp<volVectorField> tU(operator()(tphi()));
    tphi.clear();
    return tU;
}


// ************************************************************************* //
