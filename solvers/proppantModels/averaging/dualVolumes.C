/*---------------------------------------------------------------------------*\
    proppant-harness: cached dual volumes (see dualVolumes.H).
\*---------------------------------------------------------------------------*/

#include "dualVolumes.H"
#include "polyMeshTetDecomposition.H"
#include "globalMeshData.H"

namespace Foam
{
    defineTypeNameAndDebug(dualVolumes, 0);
}


Foam::dualVolumes::dualVolumes(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::MoveableMeshObject, dualVolumes>(mesh),
    volumes_(mesh.nPoints(), Zero)
{
    calculate();
}


void Foam::dualVolumes::calculate()
{
    const fvMesh& mesh = mesh_;
    volumes_ = Zero;
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        for
        (
            const tetIndices& tet
          : polyMeshTetDecomposition::cellTetIndices(mesh, celli)
        )
        {
            // The tet's volume goes to each of its three face points (the
            // fourth vertex is the cell centre, whose share is the cell's).
            const scalar v = tet.tet(mesh).mag();
            for (const label pointi : tet.faceTriIs(mesh))
            {
                volumes_[pointi] += v;
            }
        }
    }
    mesh.globalData().syncPointData
    (
        volumes_, plusEqOp<scalar>(), mapDistribute::transform()
    );
}
