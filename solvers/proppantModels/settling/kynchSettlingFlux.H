/*---------------------------------------------------------------------------*\
    proppant-harness: the settling flux of the concentration method.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::kynchSettlingFlux

Description
    The settling flux of the concentration method as a face flux.

    Relative to the slurry, particles move down at (1 - C) v(C) (Eq. 5 with
    u_s = u_f + C v j), so the settling particle flux is Kynch's batch flux
        F(C) = C (1 - C) v(C),   v(C) = hindered slip * packing cut-off.
    F rises from 0, peaks (near C = 0.18 for the paper's sand) and falls to 0
    at close packing. Above the peak kinematic waves travel upwards, so a
    plain upwind (in the settling direction) face value would be
    anti-diffusive there. The face flux is therefore Godunov's flux of F for
    a unimodal F, with "up" the cell above the face:
        C_up <= C_down:  min(F(C_up), F(C_down))
        C_up >  C_down:  F_peak if C_down <= C_peak <= C_up,
                         else max(F(C_up), F(C_down)).
    F(Ccp) = 0 makes the flux into a packed cell vanish: settling switches
    off at close packing and the bank builds from the bottom.

    F is tabulated once on nTable points in [0, Ccp] (linear interpolation)
    because the hindered speed needs a root solve; it depends only on C.
    No settling flux crosses a non-coupled boundary (walls, inlet, outlet).

\*---------------------------------------------------------------------------*/

#ifndef kynchSettlingFlux_H
#define kynchSettlingFlux_H

#include "proppantClosures.H"
#include "surfaceFields.H"

namespace Foam
{

class kynchSettlingFlux
{
    const proppantClosures& closures_;
    const label nTable_;
    scalar dC_;
    scalarList table_;
    scalar Cpeak_;
    scalar Fpeak_;

public:

    kynchSettlingFlux(const proppantClosures& closures, const label nTable = 4001);

    //- Tabulated Kynch flux F(C) [m/s]
    scalar F(const scalar C) const;

    //- The exact (not tabulated) Kynch flux, for checks
    scalar exactF(const scalar C) const;

    scalar Cpeak() const { return Cpeak_; }
    scalar Fpeak() const { return Fpeak_; }

    //- Godunov flux from the cell above (Cup) to the cell below (Cdown)
    scalar godunov(const scalar Cup, const scalar Cdown) const;

    //- The same, with F(Cup) and F(Cdown) already known
    scalar godunov
    (
        const scalar Cup,
        const scalar Cdown,
        const scalar Fup,
        const scalar Fdown
    ) const;

    //- Largest characteristic speed |F'(C)| on [0, Ccp] [m/s], for Courant
    scalar maxWaveSpeed() const;

    //- Add the settling particle flux through the faces [m3/s along Sf],
    //  given gDotSf = (g/|g| & Sf) * aperture_f / meshThickness, to flux
    //  and, unless null, to otherFlux (the concentration update's scheme and
    //  upwind fluxes), in place
    void addFaceFlux
    (
        const volScalarField& C,
        const surfaceScalarField& gDotSf,
        surfaceScalarField& flux,
        surfaceScalarField* otherFlux
    ) const;
};

} // End namespace Foam

#endif
