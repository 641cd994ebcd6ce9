/*---------------------------------------------------------------------------*\
    proppant-harness: the particle volume fraction of fracturePICFoam.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::particleFractionField

Description
    The particle volume fraction that the fluid, the particle stress and the
    packing barrier all see: the volume average of every parcel's
    nParticle*volume with the cloud's own averaging method
    (solution.averagingMethod of kinematicCloudProperties, read through
    AveragingMethod<scalar>::New), registered on the mesh as
    `particleFraction` (uncapped, not written; zero-gradient extrapolation
    at the patches, like the cloud's theta).

    With `basic` it is the cloud's theta() itself, bit for bit: OpenFOAM's
    Basic averaging divides each parcel's volume by the cell volume before
    summing, theta sums first and divides once, and the two round
    differently in the last bit, which a chaotic particle run amplifies.
    With cloudInCell it changes continuously as the parcels move; with
    dual/cachedDual it is Dual's cell field.

    update() also gives the raw per-cell fraction's maximum (theta, the
    balance file's maxParticleFraction) and how well the field keeps the
    parcel volume: (sum V alpha - sum parcel volume)/sum parcel volume.

Usage
    particleFractionField<basicKinematicMPPICCloud> fraction(cloud);
    ... cloud.evolve(); projection.apply(cloud); fraction.update();

SourceFiles
    particleFractionField.C

\*---------------------------------------------------------------------------*/

#ifndef particleFractionField_H
#define particleFractionField_H

#include "volFields.H"

namespace Foam
{

template<class CloudType>
class particleFractionField
{
    const CloudType& cloud_;

    //- The averaging method's name, and whether it is basic (theta)
    const word method_;
    const bool theta_;

    //- The fraction, registered on the mesh
    volScalarField fraction_;

    //- Largest raw cell fraction (theta) at the last update
    scalar thetaMax_;

    //- Relative error of the parcel volume in the field, last update
    scalar volumeError_;

public:

    //- The name of the field on the mesh
    static const char* const fieldName;

    //- Register the field and fill it from the cloud's parcels
    explicit particleFractionField(const CloudType& cloud);

    //- Recompute from the parcels' current positions
    void update();

    const volScalarField& operator()() const { return fraction_; }

    const word& method() const { return method_; }

    scalar thetaMax() const { return thetaMax_; }

    scalar volumeError() const { return volumeError_; }
};

} // End namespace Foam

#ifdef NoRepository
    #include "particleFractionField.C"
#endif

#endif
