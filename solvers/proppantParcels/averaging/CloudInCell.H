/*---------------------------------------------------------------------------*\
    proppant-harness: MP-PIC averaging method cloudInCell.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::CloudInCell

Description
    Multilinear cloud-in-cell averaging on hexahedral cells, an MP-PIC
    AveragingMethod (selectable as `cloudInCell`).

    Why: the raw cell sum (OpenFOAM's `basic`, the cloud's theta) moves a
    parcel's whole volume from one cell to the next when it crosses a face.
    The fluid's continuity equation then sees alpha_p jump and drives a
    spike of fluid velocity every time a parcel crosses (in a closed column
    of settling suspension the cell fluid velocity alternated between about
    -1 and +1 m/s for a mean of 3 mm/s, and the spikes grow like 1/dt).
    Here a parcel's value is spread over the cells around it by its
    distance to their centres, so the deposited field changes continuously
    as the parcel moves, and a face crossing changes nothing.

    add (the deposit): the parcel position x, from its barycentric
    coordinates in its tet, gives per mesh direction an offset t towards one
    of the two faces, t = (x - C).n / L with L the distance between the
    centres, clipped to [0, reach] (reach: where the face lies between the
    centres, 1/2 on a uniform mesh). The value goes to the cell with weight
    prod(1 - t_d), to the face neighbour in direction d with
    t_d prod_{e != d}(1 - t_e), and to the diagonal neighbours with the
    products of the t's; per unit cell volume, as OpenFOAM's averages hold
    their sums (value/V of the receiving cell). The weights sum to 1; a
    neighbour that does not exist (walls, any non-coupled boundary) gives
    its weight back to the cell it would have
    been reached from, so sum(V data) is the sum of the values added, to
    round-off. Empty directions are ignored, cyclic patches are crossed.
    The mesh data come from cloudInCellStencil (built once per mesh; see
    there for the details and the limits). Decomposed, a box cell across a
    processor face is a halo cell: its deposits go to its owner rank in
    average(), which then gives the halo its owners' values for
    interpolate, so a decomposed average equals the serial one.

    interpolate: the same weights as a gather, sum_S w_S data[cell_S], so a
    parcel reads back the field it deposits into.

    interpolateGrad: the cell gradient of the field (fvc::grad with
    zero-gradient boundaries, the gradSchemes default), computed in
    updateGrad(), constant over the cell.

    average: optional smoothing with width w (cells; 0 = none):
        (I - (w h)^2 laplacian) a_smooth = a,
    zero-gradient boundaries, h the centre distance across each face (the
    cell size along the face normal: w cells in every direction), solved
    with PCG to 1e-13; component-wise for vectors. Conservative (the
    laplacian's fluxes cancel: sum V a_smooth = sum V a up to the solver's
    residual) and bounded (an M-matrix: min a <= a_smooth <= max a).
    average(weight) smooths the sums before dividing by the weight (which
    is itself an average, smoothed alike).

Usage (kinematicCloudProperties)
    solution
    {
        averagingMethod cloudInCell;
        cloudInCellCoeffs { smoothingWidth 0; }   // optional, default 0
    }

SourceFiles
    CloudInCell.C

\*---------------------------------------------------------------------------*/

#ifndef CloudInCell_H
#define CloudInCell_H

// AveragingMethod.H needs these first.
#include "FieldField.H"
#include "volFields.H"
#include "pointFields.H"
#include "polyMeshTetDecomposition.H"
#include "AveragingMethod.H"
#include "cloudInCellStencil.H"

namespace Foam
{

template<class Type>
class CloudInCell
:
    public AveragingMethod<Type>
{
public:

    typedef typename AveragingMethod<Type>::TypeGrad TypeGrad;

private:

    //- The mesh's directions, neighbours and fold-back targets
    const cloudInCellStencil& stencil_;

    //- Smoothing width in cells (0: none)
    scalar smoothingWidth_;

    //- The cell values (the base's only field)
    Field<Type>& data_;

    //- The cell gradient
    Field<TypeGrad> dataGrad_;

    //- Decomposed: the deposits into halo cells (value x weight, not yet
    //  per volume) until average() sends them to their owners
    Field<Type> haloSums_;

    //- Decomposed: the halo cells' values after average(), for interpolate
    Field<Type> haloValues_;


    // Private Member Functions

        static scalar readSmoothingWidth(const dictionary& dict);

        //- The position of the point given in its tet
        point position(const barycentric& y, const tetIndices& tetIs) const
        {
            return tetIs.tet(this->mesh_).barycentricToPoint(y);
        }

        //- Add the halo deposits of every rank to their owner cells
        void collectHalo();

        //- Give the halo cells their owners' values
        void refreshHalo();

        //- The value of a box cell (local or halo)
        const Type& valueAt(const label c) const
        {
            return c < data_.size() ? data_[c] : haloValues_[c - data_.size()];
        }

        //- Smooth the cell values (width > 0)
        void smooth();

        virtual void updateGrad();


public:

    TypeName("cloudInCell");

    //- The selection-table constructor; dict: the cloud's solution
    //  dictionary (cloudInCellCoeffs.smoothingWidth, default 0)
    CloudInCell(const IOobject& io, const dictionary& dict, const fvMesh& mesh);

    CloudInCell(const CloudInCell<Type>& am);

    virtual autoPtr<AveragingMethod<Type>> clone() const
    {
        return autoPtr<AveragingMethod<Type>>(new CloudInCell<Type>(*this));
    }

    virtual ~CloudInCell() = default;


    // Member Functions (y: a parcel's barycentric coordinates in its tet)

        scalar smoothingWidth() const { return smoothingWidth_; }

        //- Deposit value (per cell volume) over the parcel's box
        virtual void add
        (
            const barycentric& y, const tetIndices& tetIs, const Type& value
        );

        //- Gather with the deposit's weights
        virtual Type interpolate
        (
            const barycentric& y, const tetIndices& tetIs
        ) const;

        //- The cell gradient
        virtual TypeGrad interpolateGrad
        (
            const barycentric& y, const tetIndices& tetIs
        ) const;

        //- Smooth (width > 0), then the gradient
        virtual void average();

        //- Smooth (width > 0), then divide by the weight
        virtual void average(const AveragingMethod<scalar>& weight);

        //- The cell values
        virtual tmp<Field<Type>> primitiveField() const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "CloudInCell.C"
#endif

#endif
