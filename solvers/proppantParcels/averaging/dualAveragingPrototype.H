/*---------------------------------------------------------------------------*\
    proppant-harness: one OpenFOAM Dual averaging object per mesh, to copy.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::dualAveragingPrototype

Description
    A stock AveragingMethods::Dual<Type>, built once per mesh and cached on
    it, for cachedDual to copy: Dual's constructor computes the point (dual)
    volumes of the mesh, its copy constructor copies them. MP-PIC builds
    eight averaging objects every time step, so building each from scratch
    spent 43 % of a step on the paper case recomputing the same volumes.

    A MoveableMeshObject: rebuilt when the points move, dropped on a
    topology change. The prototype is never registered and never averages
    anything: its data stay zero, so every copy starts empty, as a new Dual
    does. Dual keeps a reference to a dictionary it never reads; the
    prototype and its copies refer to the empty one held here, which lives
    as long as the mesh.

\*---------------------------------------------------------------------------*/

#ifndef dualAveragingPrototype_H
#define dualAveragingPrototype_H

// AveragingMethod.H (through Dual.H) needs these first.
#include "FieldField.H"
#include "volFields.H"
#include "pointFields.H"
#include "polyMeshTetDecomposition.H"
#include "Dual.H"
#include "MeshObject.H"

namespace Foam
{

template<class Type>
class dualAveragingPrototype
:
    public MeshObject<fvMesh, MoveableMeshObject, dualAveragingPrototype<Type>>
{
    const dictionary dict_;

    autoPtr<AveragingMethods::Dual<Type>> dual_;

    void build()
    {
        const fvMesh& mesh = this->mesh_;
        dual_.reset
        (
            new AveragingMethods::Dual<Type>
            (
                IOobject
                (
                    typeName,
                    mesh.time().timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                dict_,
                mesh
            )
        );
    }

public:

    TypeName("dualAveragingPrototype");

    explicit dualAveragingPrototype(const fvMesh& mesh)
    :
        MeshObject<fvMesh, Foam::MoveableMeshObject, dualAveragingPrototype>
        (
            mesh
        ),
        dict_()
    {
        build();
    }

    virtual ~dualAveragingPrototype() = default;

    //- The empty Dual to copy
    const AveragingMethods::Dual<Type>& dual() const
    {
        return *dual_;
    }

    virtual bool movePoints()
    {
        build();
        return true;
    }
};

} // End namespace Foam

#endif
