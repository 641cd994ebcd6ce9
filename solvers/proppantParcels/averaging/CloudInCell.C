/*---------------------------------------------------------------------------*\
    proppant-harness: MP-PIC averaging method cloudInCell (see CloudInCell.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CloudInCell.H"
#include "zeroGradientFvPatchFields.H"
#include "fvcGrad.H"
#include "fvmSup.H"
#include "fvMatrices.H"
#include "laplacianScheme.H"
#include "IStringStream.H"

namespace
{

// A cell field of the values, zero-gradient at every non-constraint patch
template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>
cellField
(
    const Foam::word& name,
    const Foam::fvMesh& mesh,
    const Foam::Field<Type>& values
)
{
    using namespace Foam;
    auto tfield = tmp<GeometricField<Type, fvPatchField, volMesh>>::New
    (
        IOobject
        (
            name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        mesh,
        dimensioned<Type>(dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    tfield.ref().primitiveFieldRef() = values;
    tfield.ref().correctBoundaryConditions();
    return tfield;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
Foam::scalar Foam::CloudInCell<Type>::readSmoothingWidth
(
    const dictionary& dict
)
{
    const dictionary& coeffs = dict.subOrEmptyDict("cloudInCellCoeffs");
    const scalar width = coeffs.getOrDefault<scalar>("smoothingWidth", 0);
    if (!(width >= 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "cloudInCell: smoothingWidth must be >= 0 (cells), got "
            << width << exit(FatalIOError);
    }
    return width;
}


template<class Type>
void Foam::CloudInCell<Type>::smooth()
{
    if (smoothingWidth_ <= 0)
    {
        return;
    }
    const fvMesh& mesh = this->mesh_;

    auto ta = cellField(this->name() + ":smoothed", mesh, data_);
    GeometricField<Type, fvPatchField, volMesh>& a = ta.ref();

    // (w h)^2 on every face, h the distance between the centres across it
    const surfaceScalarField diffusivity
    (
        "cloudInCell:diffusivity",
        sqr(smoothingWidth_/mesh.deltaCoeffs())
    );

    // The scheme is fixed here (not read from fvSchemes): the orthogonal
    // two-point laplacian keeps the matrix an M-matrix (bounded result).
    IStringStream schemeData("Gauss linear uncorrected");
    tmp<fv::laplacianScheme<Type, scalar>> laplacian
    (
        fv::laplacianScheme<Type, scalar>::New(mesh, schemeData)
    );

    fvMatrix<Type> eqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), a)
      - laplacian.ref().fvmLaplacian(diffusivity, a)
    );
    eqn.source() += mesh.V().field()*data_;

    dictionary controls;
    controls.add("solver", "PCG");
    controls.add("preconditioner", "DIC");
    controls.add("tolerance", 1e-13);
    controls.add("relTol", 0);
    controls.add("maxIter", 1000);

    // The solve is part of an average: keep it out of the log
    const int logLevel = SolverPerformance<Type>::debug;
    SolverPerformance<Type>::debug = 0;
    const SolverPerformance<Type> performance = eqn.solve(controls);
    SolverPerformance<Type>::debug = logLevel;
    if (!performance.converged())
    {
        WarningInFunction
            << "cloudInCell smoothing of " << this->name()
            << " did not converge: " << performance << endl;
    }

    data_ = a.primitiveField();
}


template<class Type>
void Foam::CloudInCell<Type>::collectHalo()
{
    const mapDistribute* map = stencil_.halo();
    if (!map)
    {
        return;
    }
    // Reverse distribution with summation: every rank's deposits into a
    // halo cell end up added to that cell on its owner rank.
    const label nCells = data_.size();
    List<Type> sums(nCells + haloSums_.size(), Zero);
    SubList<Type>(sums, haloSums_.size(), nCells) = haloSums_;
    mapDistributeBase::distribute
    (
        Pstream::commsTypes::nonBlocking,
        List<labelPair>(),
        nCells,
        map->constructMap(),
        map->constructHasFlip(),
        map->subMap(),
        map->subHasFlip(),
        sums,
        plusEqOp<Type>(),
        flipOp(),
        Type(Zero)
    );
    const scalarField& V = this->mesh_.V();
    forAll(data_, c)
    {
        data_[c] += sums[c]/V[c];
    }
    haloSums_ = Zero;
}


template<class Type>
void Foam::CloudInCell<Type>::refreshHalo()
{
    const mapDistribute* map = stencil_.halo();
    if (!map)
    {
        return;
    }
    List<Type> values(data_);
    map->distribute(values);
    haloValues_ = SubList<Type>(values, haloValues_.size(), data_.size());
}


template<class Type>
void Foam::CloudInCell<Type>::updateGrad()
{
    dataGrad_ =
        fvc::grad(cellField(this->name() + ":data", this->mesh_, data_)())
        ().primitiveField();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::CloudInCell<Type>::CloudInCell
(
    const IOobject& io, const dictionary& dict, const fvMesh& mesh
)
:
    AveragingMethod<Type>(io, dict, mesh, labelList(1, mesh.nCells())),
    stencil_(cloudInCellStencil::New(mesh)),
    smoothingWidth_(readSmoothingWidth(dict)),
    data_(FieldField<Field, Type>::operator[](0)),
    dataGrad_(mesh.nCells(), Zero),
    haloSums_(stencil_.nHalo(), Zero),
    haloValues_(stencil_.nHalo(), Zero)
{}


template<class Type>
Foam::CloudInCell<Type>::CloudInCell(const CloudInCell<Type>& am)
:
    AveragingMethod<Type>(am),
    stencil_(am.stencil_),
    smoothingWidth_(am.smoothingWidth_),
    data_(FieldField<Field, Type>::operator[](0)),
    dataGrad_(am.dataGrad_),
    haloSums_(am.haloSums_),
    haloValues_(am.haloValues_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::CloudInCell<Type>::add
(
    const barycentric& y, const tetIndices& tetIs, const Type& value
)
{
    cloudInCellStencil::weights box;
    stencil_.weightsAt(tetIs.cell(), position(y, tetIs), box);
    const scalarField& V = this->mesh_.V();
    const label nCells = data_.size();
    for (label i = 0; i < box.n; ++i)
    {
        const label c = box.cells[i];
        if (c < nCells)
        {
            data_[c] += (box.w[i]/V[c])*value;
        }
        else
        {
            haloSums_[c - nCells] += box.w[i]*value;
        }
    }
}


template<class Type>
Type Foam::CloudInCell<Type>::interpolate
(
    const barycentric& y, const tetIndices& tetIs
) const
{
    cloudInCellStencil::weights box;
    stencil_.weightsAt(tetIs.cell(), position(y, tetIs), box);
    Type result(Zero);
    for (label i = 0; i < box.n; ++i)
    {
        result += box.w[i]*valueAt(box.cells[i]);
    }
    return result;
}


template<class Type>
typename Foam::CloudInCell<Type>::TypeGrad
Foam::CloudInCell<Type>::interpolateGrad
(
    const barycentric&, const tetIndices& tetIs
) const
{
    return dataGrad_[tetIs.cell()];
}


template<class Type>
void Foam::CloudInCell<Type>::average()
{
    collectHalo();
    smooth();
    updateGrad();
    refreshHalo();
}


template<class Type>
void Foam::CloudInCell<Type>::average(const AveragingMethod<scalar>& weight)
{
    collectHalo();
    smooth();
    // The base divides by max(weight, SMALL) and updates the gradient
    AveragingMethod<Type>::average(weight);
    refreshHalo();
}


template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::CloudInCell<Type>::primitiveField() const
{
    return tmp<Field<Type>>(data_);
}


// ************************************************************************* //
