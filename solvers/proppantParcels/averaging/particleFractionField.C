/*---------------------------------------------------------------------------*\
    proppant-harness: the particle volume fraction of fracturePICFoam (see
    particleFractionField.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleFractionField.H"
#include "slotAperture.H"
// AveragingMethod.H needs these first.
#include "FieldField.H"
#include "pointFields.H"
#include "polyMeshTetDecomposition.H"
#include "AveragingMethod.H"
#include "extrapolatedCalculatedFvPatchFields.H"

template<class CloudType>
const char* const Foam::particleFractionField<CloudType>::fieldName =
    "particleFraction";


template<class CloudType>
Foam::particleFractionField<CloudType>::particleFractionField
(
    const CloudType& cloud
)
:
    cloud_(cloud),
    method_(cloud.solution().dict().template get<word>("averagingMethod")),
    theta_(method_ == "basic"),
    fraction_
    (
        IOobject
        (
            fieldName, cloud.mesh().time().timeName(), cloud.mesh(),
            IOobject::NO_READ, IOobject::NO_WRITE, true
        ),
        cloud.mesh(),
        dimensionedScalar(dimless, Zero),
        extrapolatedCalculatedFvPatchScalarField::typeName
    ),
    thetaMax_(0),
    volumeError_(0)
{
    Info<< "Particle fraction: the " << method_ << " average of the parcel"
        << " volumes (" << fieldName << "), seen by the fluid, the particle"
        << " stress and the packing barrier" << nl << endl;
    update();
}


template<class CloudType>
void Foam::particleFractionField<CloudType>::update()
{
    typedef typename CloudType::parcelType parcelType;
    const fvMesh& mesh = cloud_.mesh();
    // A cell holds its gap volume V w/aperture (V for the uniform aperture)
    const slotAperture& slot = slotAperture::New(mesh);
    const scalarField& V = slot.gapVolume();

    // The parcel volume of each cell: theta's numerator
    scalarField parcelVolume(mesh.nCells(), Zero);

    if (theta_)
    {
        fraction_ = cloud_.theta()/slot.ratio();
        for (const parcelType& p : cloud_)
        {
            parcelVolume[p.cell()] += p.nParticle()*p.volume();
        }
        thetaMax_ = gMax(fraction_.primitiveField());
    }
    else
    {
        autoPtr<AveragingMethod<scalar>> average
        (
            AveragingMethod<scalar>::New
            (
                IOobject
                (
                    cloud_.name() + ":" + fieldName,
                    mesh.time().timeName(), mesh,
                    IOobject::NO_READ, IOobject::NO_WRITE, false
                ),
                cloud_.solution().dict(),
                mesh
            )
        );
        for (const parcelType& p : cloud_)
        {
            const scalar v = p.nParticle()*p.volume();
            parcelVolume[p.cell()] += v;
            average->add(p.coordinates(), p.currentTetIndices(), v);
        }
        average->average();
        fraction_.primitiveFieldRef() = average->primitiveField()/slot.ratio().primitiveField();
        fraction_.correctBoundaryConditions();
        thetaMax_ = gMax(parcelVolume/V);
    }

    const scalar total = gSum(parcelVolume);
    const scalar held = gSum(fraction_.primitiveField()*V);
    volumeError_ = total > 0 ? (held - total)/total : held;

    Info<< "Particle fraction (" << method_ << "): max "
        << gMax(fraction_.primitiveField()) << " (cell sum theta: " << thetaMax_
        << "), parcel volume " << total << " m^3 kept to " << volumeError_
        << endl;
}


// ************************************************************************* //
