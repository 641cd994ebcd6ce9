/*---------------------------------------------------------------------------*\
    proppant-harness

Class
    Foam::dualVolumes

Description
    The dual (point) volumes of the MP-PIC dual averaging: each point's share
    of the tets (cell centre + face triangle) it belongs to, summed over
    processors. They depend on the mesh only, so they are computed once and
    cached on it (a MoveableMeshObject: recomputed when the points move,
    dropped on a topology change), instead of in every averaging object that
    every time step creates (OpenFOAM's Dual recomputes them each time: 40 %
    of an MP-PIC step on the paper case).

\*---------------------------------------------------------------------------*/

#ifndef dualVolumes_H
#define dualVolumes_H

#include "MeshObject.H"
#include "fvMesh.H"

namespace Foam
{

class dualVolumes
:
    public MeshObject<fvMesh, MoveableMeshObject, dualVolumes>
{
    scalarField volumes_;

    void calculate();

public:

    TypeName("dualVolumes");

    explicit dualVolumes(const fvMesh& mesh);

    virtual ~dualVolumes() = default;

    //- Dual volume of each point [m3]
    const scalarField& volumes() const
    {
        return volumes_;
    }

    virtual bool movePoints()
    {
        calculate();
        return true;
    }
};

} // End namespace Foam

#endif
