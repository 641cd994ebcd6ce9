/*---------------------------------------------------------------------------*\
    proppant-harness: the options of fracturePICFoam.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::fracturePICControls

Description
    The entries of constant/caseParameters that fracturePICFoam itself reads
    (the cloud reads its own through kinematicCloudProperties), checked
    against the parameter registry: gravity, aperture, leakOffRate,
    minFluidFraction, the wallFriction switch and the cloud's randomSeed.

SourceFiles
    fracturePICControls.C

\*---------------------------------------------------------------------------*/

#ifndef fracturePICControls_H
#define fracturePICControls_H

#include "dimensionedVector.H"
#include "dimensionedScalar.H"
#include "Switch.H"

namespace Foam
{

class dictionary;

class fracturePICControls
{
    dimensionedVector g_;
    dimensionedScalar aperture_;
    dimensionedScalar leakOffRate_;
    scalar minFluidFraction_;
    Switch wallFriction_;
    label randomSeed_;

public:

    explicit fracturePICControls(const dictionary& caseParameters);

    //- Gravity [m/s^2]: the parcels' weight (the fluid feels none, its
    //  pressure is the net pressure)
    const dimensionedVector& g() const { return g_; }

    //- Fracture width w [m]
    const dimensionedScalar& aperture() const { return aperture_; }

    //- Fluid leak-off per unit aperture volume [1/s]
    const dimensionedScalar& leakOffRate() const { return leakOffRate_; }

    //- Floor of the fluid fraction the fluid equations see
    scalar minFluidFraction() const { return minFluidFraction_; }

    //- Barree-Conway wall friction on the fluid
    bool wallFriction() const { return wallFriction_; }

    //- Seed of the cloud's random numbers (injection positions): processor
    //  p of n starts its generator at randomSeed*n + p, so 0 is OpenFOAM's
    //  own default (the processor number)
    label randomSeed() const { return randomSeed_; }
};

} // End namespace Foam

#endif
