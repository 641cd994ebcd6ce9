/*---------------------------------------------------------------------------*\
    proppant-harness: the settling of several proppant classes in the
    concentration method.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::multiClassSettling

Description
    Hindered settling of N proppant classes (caseParameters' proppantClasses:
    each its own dParticle and rhoParticle) in one slurry, the multi-class
    form of the single-class closure (Masliyah 1979; Lockett & Bassoon 1979):
    class i feels Wen-Yu drag at the total fluid fraction alpha_f = 1 - C,
    C = sum_j C_j, and its buoyant weight in the suspension,

        D_i(v_i) v_i = g'_i = (rho_i - rho_s) g / (rho_i alpha_f),
        rho_s = rho_f alpha_f + sum_j rho_j C_j,

    (D_i: proppantClosures::drag with the class's density and diameter; a
    class lighter than the suspension rises, v_i < 0). With one class
    g'_i = (1 - rho_f/rho_p) g, today's hindered slip. Relative to the slurry
    (the volume-averaged velocity) class i moves down at

        W_i = (v_i - sum_j C_j v_j) f(C),

    f the packing cut-off of the total: every class stops at packing of the
    total. One class: W = (1 - C) v f(C), the Kynch flux C W of
    kynchSettlingFlux.

    The face flux of class i, "up" the cell above the face, is the monotone
    flux of Buerger, Garcia, Karlsen & Towers (2008) and Buerger, Mulet &
    Villada (2013) for these kinematic models:
        F_i = C_i,up max(W_i(down), 0) + C_i,down min(W_i(up), 0),
    the concentration from upstream, the hindering from downstream; into a
    packed cell W_i = 0, so no class enters it. No settling flux crosses a
    non-coupled boundary.

    The Courant number takes the fastest of the classes' single-class Kynch
    waves, times waveSpeedFactor (1.5) for the coupling between classes.

    The solver's slips come from one table instead of a root solve per
    class and cell: with Re = alpha_f rho_f d v/mu the balance D v = g'
    reads Re CdRe(Re)/24 = Q, Q = g' alpha_f rho_f d/(24 a mu) and
    a = 0.75 mu alpha_f^-n/(rho_p d^2), the same for every class and
    concentration; Re(Q) is tabulated on 20001 points uniform in log Q
    (Stokes' Re = Q below the table, Newton's above), which puts the slip
    within 1e-7 of the root solve (exactSlips, which the closure table and
    the tests use).

    Python mirror: harness/closures.py (class_slips, class_velocities).

SourceFiles
    multiClassSettling.C

\*---------------------------------------------------------------------------*/

#ifndef multiClassSettling_H
#define multiClassSettling_H

#include "proppantClosures.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "UPtrList.H"

namespace Foam
{

class multiClassSettling
{
    const proppantClosures& mixture_;
    wordList names_;
    PtrList<proppantClosures> classes_;
    scalar maxWaveSpeed_;

    //- log Re(Q) on a uniform grid of log Q from lnQmin_ by dlnQ_
    scalarList reynolds_;
    scalar lnQmin_;
    scalar dlnQ_;

    //- Re solving Re CdRe(Re)/24 = Q
    static scalar reynoldsOf(const scalar Q);

    //- Re(Q) from the table
    scalar tabulatedReynolds(const scalar Q) const;

    //- The slips, each from solve(class, C, |g'|)
    template<class Solve>
    void slipsBy(const UList<scalar>& Ci, UList<scalar>& v, const Solve& solve)
        const;

public:

    //- The safety factor on the fastest single-class wave speed
    static constexpr scalar waveSpeedFactor = 1.5;

    //- Whether a case has proppant classes
    static bool active(const dictionary& caseParameters)
    {
        return caseParameters.found("proppantClasses");
    }

    //- From caseParameters' proppantClasses, on the mixture's closures
    multiClassSettling
    (
        const proppantClosures& mixture,
        const dictionary& caseParameters
    );

    label size() const { return classes_.size(); }
    const wordList& names() const { return names_; }
    const proppantClosures& closures(const label i) const
    {
        return classes_[i];
    }

    //- Slip of each class relative to the fluid, along g [m/s], at the
    //  class concentrations Ci (tabulated: the solver's)
    void slips(const UList<scalar>& Ci, UList<scalar>& v) const;

    //- The same by the root solve of each class's balance
    void exactSlips(const UList<scalar>& Ci, UList<scalar>& v) const;

    //- Settling velocity of each class relative to the slurry, along g,
    //  with the packing cut-off of the total [m/s]
    void velocities(const UList<scalar>& Ci, UList<scalar>& W) const;

    //- Courant bound of the settling waves [m/s]
    scalar maxWaveSpeed() const { return maxWaveSpeed_; }

    //- The settling fluxes of the classes through the faces [m3/s along
    //  Sf], given gDotSf = (g/|g| & Sf) * aperture_f / meshThickness
    PtrList<surfaceScalarField> faceFluxes
    (
        const UPtrList<volScalarField>& C,
        const surfaceScalarField& gDotSf
    ) const;

    //- The proppant-volume-weighted settling speed relative to the slurry,
    //  sum_i C_i W_i / C, for output [m/s]
    tmp<volScalarField> meanSettlingSpeed
    (
        const UPtrList<volScalarField>& C
    ) const;
};

} // End namespace Foam

#endif
