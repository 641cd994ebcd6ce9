/*---------------------------------------------------------------------------*\
    proppant-harness

Class
    Foam::cachedDual

Description
    MP-PIC averaging method `cachedDual`: the dual averaging of OpenFOAM's
    `dual` method (values held at the cell centres and at the points, a
    parcel's contribution spread over the four vertices of its tet by its
    barycentric coordinates, each divided by a quarter of the vertex's
    volume; interpolation back by the same coordinates), with the point
    volumes taken from the mesh's cached dualVolumes instead of recomputed
    by each of the eight averaging objects that MP-PIC creates per time step.
    Same arithmetic in the same order, so results equal `dual`'s.

    Select it in constant/kinematicCloudProperties:
        solution { averagingMethod cachedDual; }

\*---------------------------------------------------------------------------*/

#ifndef cachedDual_H
#define cachedDual_H

// AveragingMethod.H relies on these being included first.
#include "FieldField.H"
#include "volFields.H"
#include "pointFields.H"
#include "tetIndices.H"
#include "polyMeshTetDecomposition.H"
#include "AveragingMethod.H"
#include "dualVolumes.H"

namespace Foam
{

template<class Type>
class cachedDual
:
    public AveragingMethod<Type>
{
    typedef typename AveragingMethod<Type>::TypeGrad TypeGrad;

    const scalarField& volumeCell_;
    const scalarField& volumeDual_;

    //- The two parts of the FieldField: cell values, point values
    Field<Type>& dataCell_;
    Field<Type>& dataDual_;

    static labelList sizing(const fvMesh& mesh)
    {
        return labelList({mesh.nCells(), mesh.nPoints()});
    }

    void syncDualData()
    {
        this->mesh_.globalData().syncPointData
        (
            dataDual_, plusEqOp<Type>(), mapDistribute::transform()
        );
    }

public:

    TypeName("cachedDual");

    cachedDual(const IOobject& io, const dictionary& dict, const fvMesh& mesh)
    :
        AveragingMethod<Type>(io, dict, mesh, sizing(mesh)),
        volumeCell_(mesh.V()),
        volumeDual_(dualVolumes::New(mesh).volumes()),
        dataCell_(FieldField<Field, Type>::operator[](0)),
        dataDual_(FieldField<Field, Type>::operator[](1))
    {}

    cachedDual(const cachedDual<Type>& am)
    :
        AveragingMethod<Type>(am),
        volumeCell_(am.volumeCell_),
        volumeDual_(am.volumeDual_),
        dataCell_(FieldField<Field, Type>::operator[](0)),
        dataDual_(FieldField<Field, Type>::operator[](1))
    {}

    virtual autoPtr<AveragingMethod<Type>> clone() const
    {
        return autoPtr<AveragingMethod<Type>>(new cachedDual<Type>(*this));
    }

    virtual ~cachedDual() = default;

    //- Spread a parcel's value over the vertices of its tet
    virtual void add
    (
        const barycentric& coordinates,
        const tetIndices& tetIs,
        const Type& value
    )
    {
        const triFace tri(tetIs.faceTriIs(this->mesh_));
        const label celli = tetIs.cell();
        dataCell_[celli] += coordinates[0]*value/(0.25*volumeCell_[celli]);
        for (label i = 0; i < 3; ++i)
        {
            dataDual_[tri[i]] +=
                coordinates[i + 1]*value/(0.25*volumeDual_[tri[i]]);
        }
    }

    //- The value at a position: linear in the tet
    virtual Type interpolate
    (
        const barycentric& coordinates,
        const tetIndices& tetIs
    ) const
    {
        const triFace tri(tetIs.faceTriIs(this->mesh_));
        return
            coordinates[0]*dataCell_[tetIs.cell()]
          + coordinates[1]*dataDual_[tri[0]]
          + coordinates[2]*dataDual_[tri[1]]
          + coordinates[3]*dataDual_[tri[2]];
    }

    //- The gradient in the tet of that linear field
    virtual TypeGrad interpolateGrad
    (
        const barycentric& coordinates,
        const tetIndices& tetIs
    ) const
    {
        const triFace tri(tetIs.faceTriIs(this->mesh_));
        const label celli = tetIs.cell();
        const pointField& points = this->mesh_.points();
        const vector& centre = this->mesh_.C()[celli];

        // Rows of T map a point's offset from the centre to the barycentric
        // coordinates of the three face points; the centre's is 1 - their sum.
        const tensor T
        (
            inv
            (
                tensor
                (
                    points[tri[0]] - centre,
                    points[tri[1]] - centre,
                    points[tri[2]] - centre
                )
            )
        );
        const vector t(-T.T().x() - T.T().y() - T.T().z());
        const TypeGrad S(dataDual_[tri[0]], dataDual_[tri[1]], dataDual_[tri[2]]);
        return (T & S) + (t*dataCell_[celli]);
    }

    virtual void average()
    {
        syncDualData();
        AveragingMethod<Type>::average();
    }

    virtual void average(const AveragingMethod<scalar>& weight)
    {
        syncDualData();
        AveragingMethod<Type>::average(weight);
    }

    virtual tmp<Field<Type>> primitiveField() const
    {
        return tmp<Field<Type>>(dataCell_);
    }
};

} // End namespace Foam

#endif
