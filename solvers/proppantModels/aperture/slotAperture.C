/*---------------------------------------------------------------------------*\
    proppant-harness: the fracture aperture over the slot (see slotAperture.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slotAperture.H"
#include "IOdictionary.H"
#include "caseParameterChecks.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(slotAperture, 0);
}


namespace
{

const Foam::IOdictionary& caseParametersOf(const Foam::fvMesh& mesh)
{
    return mesh.lookupObject<Foam::IOdictionary>("caseParameters");
}

Foam::IOobject cacheField(const Foam::word& name, const Foam::fvMesh& mesh)
{
    return Foam::IOobject
    (
        name, mesh.time().timeName(), mesh,
        Foam::IOobject::NO_READ, Foam::IOobject::NO_WRITE, false
    );
}

// Index i of the grid interval [x[i], x[i+1]] that holds v (clamped)
Foam::label interval(const Foam::scalarField& x, const Foam::scalar v)
{
    const auto upper = std::upper_bound(x.cbegin(), x.cend(), v);
    const Foam::label i = Foam::label(upper - x.cbegin()) - 1;
    return Foam::max(Foam::label(0), Foam::min(i, x.size() - 2));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slotAperture::slotAperture(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::GeometricMeshObject, slotAperture>(mesh),
    profile_(proppantParameters::read_apertureProfile(caseParametersOf(mesh))),
    nominal_(readParameter(caseParametersOf(mesh), "aperture")),
    end_(readParameter(caseParametersOf(mesh), "apertureEnd")),
    axis_
    (
        proppantParameters::read_apertureAxis(caseParametersOf(mesh))
     == proppantParameters::apertureAxisType::X ? 0 : 1
    ),
    span_
    (
        readParameter(caseParametersOf(mesh), axis_ == 0 ? "length" : "height")
    ),
    ratio_
    (
        cacheField("slotApertureRatio", mesh),
        mesh,
        dimensionedScalar("one", dimless, 1)
    ),
    ratioFace_
    (
        cacheField("slotApertureRatioFace", mesh),
        mesh,
        dimensionedScalar("one", dimless, 1)
    ),
    gapVolume_(mesh.V().field())
{
    if (uniform())
    {
        return;
    }
    if (profile_ == proppantParameters::apertureProfileType::TABLE)
    {
        readTable(mesh);
    }

    // The profile at every centre; patch values at the patch face centres
    // (an empty patch holds none)
    const volVectorField& C = mesh.C();
    forAll(C, celli)
    {
        ratio_[celli] = value(C[celli])/nominal_;
    }
    const surfaceVectorField& Cf = mesh.Cf();
    forAll(Cf, facei)
    {
        ratioFace_[facei] = value(Cf[facei])/nominal_;
    }
    forAll(mesh.boundary(), patchi)
    {
        const vectorField& faceCentres = Cf.boundaryField()[patchi];
        scalarField& cellSide = ratio_.boundaryFieldRef()[patchi];
        scalarField& faceSide = ratioFace_.boundaryFieldRef()[patchi];
        forAll(faceCentres, facei)
        {
            cellSide[facei] = value(faceCentres[facei])/nominal_;
            faceSide[facei] = cellSide[facei];
        }
    }

    // Coupled (cyclic, processor) patches hold the cell value beyond, as an
    // internal face sees it
    ratio_.correctBoundaryConditions();

    gapVolume_ *= ratio_.primitiveField();
    checkGrainFits(caseParametersOf(mesh));
    Info<< "Aperture: " << proppantParameters::apertureProfileNames()[profile_]
        << " profile, w from " << minValue() << " to " << maxValue()
        << " m over the cells (mesh thickness " << nominal_ << " m)" << nl
        << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slotAperture::readTable(const fvMesh& mesh)
{
    const IOdictionary table
    (
        IOobject
        (
            "apertureTable", mesh.time().constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    tableX_ = table.get<scalarField>("x");
    tableY_ = table.get<scalarField>("y");
    tableW_ = table.get<scalarField>("w");

    for (const word axis : {"x", "y"})
    {
        const scalarField& grid = axis == "x" ? tableX_ : tableY_;
        if (grid.size() < 2)
        {
            FatalIOErrorInFunction(table)
                << "apertureTable: '" << axis << "' needs at least 2 points, got "
                << grid.size() << exit(FatalIOError);
        }
        for (label i = 1; i < grid.size(); ++i)
        {
            if (grid[i] <= grid[i - 1])
            {
                FatalIOErrorInFunction(table)
                    << "apertureTable: '" << axis << "' must ascend; point "
                    << i << " (" << grid[i] << " m) is not above point "
                    << i - 1 << " (" << grid[i - 1] << " m)"
                    << exit(FatalIOError);
            }
        }
    }
    if (tableW_.size() != tableX_.size()*tableY_.size())
    {
        FatalIOErrorInFunction(table)
            << "apertureTable: 'w' holds " << tableW_.size()
            << " values; the grid " << tableX_.size() << " x "
            << tableY_.size() << " needs " << tableX_.size()*tableY_.size()
            << " (row by row, y outer)" << exit(FatalIOError);
    }
    if (gMin(tableW_) <= 0)
    {
        FatalIOErrorInFunction(table)
            << "apertureTable: every 'w' must be > 0 m; the smallest is "
            << gMin(tableW_) << exit(FatalIOError);
    }
}


Foam::scalar Foam::slotAperture::tableValue(const point& pt) const
{
    const label nx = tableX_.size();
    const scalar x = min(max(pt.x(), tableX_.first()), tableX_.last());
    const scalar y = min(max(pt.y(), tableY_.first()), tableY_.last());
    const label i = interval(tableX_, x);
    const label j = interval(tableY_, y);
    const scalar fx = (x - tableX_[i])/(tableX_[i + 1] - tableX_[i]);
    const scalar fy = (y - tableY_[j])/(tableY_[j + 1] - tableY_[j]);
    const auto w = [&](label a, label b) { return tableW_[b*nx + a]; };
    return
        (1 - fx)*(1 - fy)*w(i, j) + fx*(1 - fy)*w(i + 1, j)
      + (1 - fx)*fy*w(i, j + 1) + fx*fy*w(i + 1, j + 1);
}


void Foam::slotAperture::checkGrainFits(const dictionary& caseParameters) const
{
    const scalar d = readParameter(caseParameters, "dParticle");
    if (d >= minValue())
    {
        FatalIOErrorInFunction(caseParameters)
            << "dParticle = " << d << " m must be smaller than the narrowest"
            << " aperture of the "
            << proppantParameters::apertureProfileNames()[profile_]
            << " profile, " << minValue() << " m (a grain must fit in the"
            << " fracture)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::slotAperture::value(const point& pt) const
{
    switch (profile_)
    {
        case proppantParameters::apertureProfileType::LINEAR:
        {
            const scalar s = min(max(pt[axis_]/span_, scalar(0)), scalar(1));
            return nominal_ + (end_ - nominal_)*s;
        }
        case proppantParameters::apertureProfileType::TABLE:
        {
            return tableValue(pt);
        }
        default:
        {
            return nominal_;
        }
    }
}


// ************************************************************************* //
