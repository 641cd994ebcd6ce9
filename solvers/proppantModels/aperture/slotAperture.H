/*---------------------------------------------------------------------------*\
    proppant-harness: the fracture aperture over the slot.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::slotAperture

Description
    The aperture w(x, y) of caseParameters' apertureProfile, a mesh-level
    cache (one per mesh) that both solvers and the parcel models share:
      - uniform: w = aperture everywhere (the paper's slot);
      - linear:  w = aperture + (apertureEnd - aperture) s/span, s the cell or
                 face centre's coordinate along apertureAxis (x: span = length,
                 y: span = height), clamped to [0, span];
      - table:   bilinear in the grid of constant/apertureTable (x, y, w row
                 by row, y outer), the edge values beyond the grid.
    The mesh thickness is the nominal aperture; the solvers use the ratio
    w/aperture (exactly 1 for uniform, so the paper's cases are unchanged) to
    turn mesh volumes and face fluxes into the gap's. Python mirror:
    harness/case/aperture.py (aperture_at).

\*---------------------------------------------------------------------------*/

#ifndef slotAperture_H
#define slotAperture_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "proppantParameterRegistry.H"

namespace Foam
{

class slotAperture
:
    public MeshObject<fvMesh, GeometricMeshObject, slotAperture>
{
    // Private data

        const proppantParameters::apertureProfileType profile_;

        //- The nominal aperture (the mesh thickness) and a linear profile's
        //  far-end value [m]
        const scalar nominal_;
        const scalar end_;

        //- A linear profile's direction (0: x, 1: y) and its span [m]
        const direction axis_;
        const scalar span_;

        //- A table's grid: x (nx), y (ny), w (nx*ny, y outer)
        scalarField tableX_;
        scalarField tableY_;
        scalarField tableW_;

        //- w/aperture at the cells (and patch faces) and at the faces
        volScalarField ratio_;
        surfaceScalarField ratioFace_;

        //- The gap volume of each cell, V w/aperture [m^3]
        scalarField gapVolume_;


    // Private Member Functions

        void readTable(const fvMesh& mesh);
        scalar tableValue(const point& pt) const;
        void checkGrainFits(const dictionary& caseParameters) const;


public:

    TypeName("slotAperture");

    //- From the mesh's registered caseParameters
    explicit slotAperture(const fvMesh& mesh);

    virtual ~slotAperture() = default;


    // Member Functions

        //- Whether w = aperture everywhere
        bool uniform() const
        {
            return profile_ == proppantParameters::apertureProfileType::UNIFORM;
        }

        //- The nominal aperture, the mesh thickness [m]
        scalar nominal() const { return nominal_; }

        //- w at a point [m]
        scalar value(const point& pt) const;

        //- w/aperture at the cells and patch faces
        const volScalarField& ratio() const { return ratio_; }

        //- w/aperture at the faces
        const surfaceScalarField& ratioFace() const { return ratioFace_; }

        //- The gap volume of each cell, V w/aperture [m^3]: what a cell holds
        //  (exactly V for the uniform profile)
        const scalarField& gapVolume() const { return gapVolume_; }

        //- The smallest and largest w over the cells [m]
        scalar minValue() const { return nominal_*gMin(ratio_.primitiveField()); }
        scalar maxValue() const { return nominal_*gMax(ratio_.primitiveField()); }
};


} // End namespace Foam

#endif

// ************************************************************************* //
