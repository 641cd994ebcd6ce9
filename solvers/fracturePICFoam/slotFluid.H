/*---------------------------------------------------------------------------*\
    proppant-harness: the carrier fluid of fracturePICFoam.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::slotFluid

Description
    The fluid of the MP-PIC method in a fracture slot (Zeng & Li 2020,
    Eqs. 10-11), depth-averaged over the aperture w on a one-cell-thick mesh
    of thickness aperture; with a varying aperture (slotAperture) every
    fluid volume and flux is weighted by r = w/aperture (r = 1 and the paper's
    equations for the uniform profile):

        continuity (10)   d(alpha_f r)/dt + div(alpha_f r u_f) = -r leakOffRate
        momentum (11)     d(alpha_f r u_f)/dt + div(alpha_f r u_f u_f)
                            = -r grad(p) + div(alpha_f r nu tau(u_f))
                              - alpha_f r Kwall u_f + f_p/rho_f

    (f_p per mesh volume: the parcels of a cell act on the cell's fluid),
    with p the kinematic net pressure (the fluid's hydrostatic part removed,
    as the paper's Eq. 12 does: the fluid feels no gravity, the parcels feel
    it with their buoyancy), Kwall = 12 mu(alpha_p)/(rho_f w^2) the
    depth-averaged Poiseuille friction of the two fracture faces (the local
    w) with the
    Barree-Conway viscosity of the local particle fraction, and f_p the
    momentum the parcels exchange with the fluid (its implicit part stays in
    the matrix, its explicit part enters the pressure equation as a flux).

    One time step, after the parcels moved:
      updatePhaseFraction   alpha_p from the particle fraction (the
                            parcels' average, particleFractionField),
                            capped; alpha_f, its face values and flux; Kwall
      setParcelSource       the parcels' momentum source
      predictMomentum       assemble Eq. 11 (and, with momentumPredictor,
                            solve it with the last pressure gradient)
      correctPressure       the pressure equation from Eq. 10 with the
                            momentum equation's velocity, then the
                            conservative flux and the cell velocity
      correctVelocity       the cell velocity of the final fluxes

SourceFiles
    slotFluid.C

\*---------------------------------------------------------------------------*/

#ifndef slotFluid_H
#define slotFluid_H

#include "fvMatrices.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "pimpleControl.H"

namespace Foam
{

class proppantClosures;
class fracturePICControls;
class slotAperture;
class faceToCellReconstruction;

class slotFluid
{
    // References

        const fvMesh& mesh_;
        pimpleControl& pimple_;
        const proppantClosures& closures_;
        const fracturePICControls& controls_;
        const slotAperture& slot_;
        const faceToCellReconstruction& reconstruct_;

    // Fluid constants

        const dimensionedScalar rhoFluid_;

        //- Kinematic viscosity; its name "nuFluid" is part of the name of the
        //  viscous-stress term in fvSchemes
        const dimensionedScalar nuFluid_;

    // Solved fields

        //- Fluid velocity u_f [m/s]
        volVectorField U_;

        //- Kinematic net pressure [m^2/s^2]
        volScalarField p_;

        //- Fluid volume flux through the faces (of the fluid velocity, not
        //  weighted by alpha_f) [m^3/s]
        surfaceScalarField phi_;

        label pRefCell_;
        scalar pRefValue_;

    // Carrier fields the cloud interpolates (kinematicCloudProperties
    // interpolationSchemes: rho, U, mu)

        volScalarField rho_;
        volScalarField mu_;

    // Phase fractions

        //- alpha_f, "alpha.fluid": the drag model reads it by this name
        volScalarField alphaFluid_;

        //- alpha_p as the fluid equations see it (capped), written
        volScalarField alphaParticle_;

        //- alpha_f r where the aperture varies (fluidVolume() gives it)
        volScalarField fluidVolume_;

        //- alpha_f r on the faces, and alpha_f r phi ("alphaPhi": fvSchemes
        //  names the convection term by it)
        surfaceScalarField alphaFluidFace_;
        surfaceScalarField alphaPhi_;

        //- Wall friction rate Kwall [1/s], written so that a user sees where
        //  the slot resists the flow
        volScalarField Kwall_;

        //- Largest raw cell fraction (theta) this step
        scalar thetaMax_;

    // The parcels' momentum source of this step

        //- Implicit part (the source moved into parcelForce_)
        autoPtr<fvVectorMatrix> parcelDrag_;

        //- Explicit part, per unit volume
        volVectorField parcelForce_;

    // The momentum equation of the current outer iteration, and what the
    // pressure corrector takes from it

        autoPtr<fvVectorMatrix> UEqn_;

        //- 1/A of the momentum matrix, in the cells and on the faces
        autoPtr<volScalarField> rAU_;
        autoPtr<surfaceScalarField> rAUf_;

        //- Flux of the parcels' explicit force, rAU f_p/rho_f
        autoPtr<surfaceScalarField> parcelForceFlux_;


    // Private Member Functions

        //- The fluid volume per mesh volume, alpha_f r: alpha_f itself for
        //  the uniform aperture (the term names in fvSchemes stay the
        //  paper's)
        const volScalarField& fluidVolume() const;

        //- The pressure equation of Eq. 10 for the predicted flux phiHbyA:
        //  solved, then the conservative flux and cell velocity from it
        void solvePressure
        (
            const volVectorField& HbyA,
            const surfaceScalarField& phiHbyA
        );


public:

    // Constructors

        //- Read U and p; the fluid fractions are 1 until the cloud exists
        //  (setPhaseFraction)
        slotFluid
        (
            const fvMesh& mesh,
            pimpleControl& pimple,
            const proppantClosures& closures,
            const fracturePICControls& controls
        );


    // Access

        volVectorField& U() { return U_; }
        const volScalarField& rho() const { return rho_; }
        const volScalarField& mu() const { return mu_; }

        //- Largest raw cell fraction (theta) this step, for the balance file
        scalar thetaMax() const { return thetaMax_; }


    // Evolution

        //- The phase fractions of parcels at particle fraction alpha (the
        //  initial parcels): alpha_p = min(alpha, 1 - minFluidFraction),
        //  alpha_f = 1 - alpha_p, and the face values and flux of alpha_f
        void setPhaseFraction(const volScalarField& particleFraction);

        //- The phase fractions and the wall friction after the parcels
        //  moved; thetaMax: the largest raw cell fraction (balance file)
        void updatePhaseFraction
        (
            const volScalarField& particleFraction,
            const scalar thetaMax
        );

        //- The parcels' momentum source (the cloud's SU(U)) for this step
        void setParcelSource(tmp<fvVectorMatrix> SU);

        //- Assemble Eq. 11 and, with momentumPredictor, solve it with the
        //  pressure gradient of the last pressure
        void predictMomentum();

        //- One pressure correction (Eq. 10)
        void correctPressure();

        //- The cell velocity of the final face fluxes
        void correctVelocity();
};

} // End namespace Foam

#endif
