/*---------------------------------------------------------------------------*\
    proppant-harness: the options of fracturePICFoam.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::fracturePICControls

Description
    The entries of constant/caseParameters that fracturePICFoam itself reads
    (the cloud reads its own through kinematicCloudProperties), checked
    against the parameter registry: gravity, aperture, leakOffRate,
    minFluidFraction and the wallFriction switch.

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
};

} // End namespace Foam

#endif
