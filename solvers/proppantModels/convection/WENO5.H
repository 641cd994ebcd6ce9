/*---------------------------------------------------------------------------*\
    proppant-harness: the WENO5 face interpolation of the concentration
    method.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::WENO5

Description
    Fifth-order WENO face interpolation of a scalar (Jiang & Shu 1996), from
    the upwind side given by the sign of the face flux:

        div(phiS,C)     Gauss WENO5;

    It is upwind<scalar> plus an explicit correction (corrected() is true):
    correction = WENO face value - upwind face value, so fvc::flux and
    gaussConvectionScheme work unchanged (explicit use only: fvm::div would
    treat the correction as a deferred source).

    With the upwind cell i and the face i+1/2, values v1..v5 = C(i-2..i+2):
        q0 = ( 2 v1 - 7 v2 + 11 v3)/6
        q1 = (  -v2 + 5 v3 +  2 v4)/6
        q2 = ( 2 v3 + 5 v4 -    v5)/6
        b0 = 13/12 (v1 - 2 v2 + v3)^2 + 1/4 (v1 - 4 v2 + 3 v3)^2
        b1 = 13/12 (v2 - 2 v3 + v4)^2 + 1/4 (v2 - v4)^2
        b2 = 13/12 (v3 - 2 v4 + v5)^2 + 1/4 (3 v3 - 4 v4 + v5)^2
        a_k = d_k/(eps + b_k)^2,  d = (1/10, 6/10, 3/10),  eps = 1e-6
        C_f = sum a_k q_k / sum a_k
    eps = 1e-6 is the WENO-JS standard; C is a volume fraction of order 0.1,
    so the smoothness indicators are not scale-free but of a fixed scale.

    Near boundaries (see WENO5Stencil): WENO3 (Jiang-Shu third order, two
    stencils {i-1, i}, {i, i+1}, d = (1/3, 2/3)) when i-2 or i+2 is missing,
    first-order upwind when i-1 is missing; non-cyclic boundary faces keep
    the patch value (no correction). Boundedness is not the scheme's job:
    see boundedFluxLimiter.

    On a uniform Cartesian mesh with C taken as point values at the cell
    centres this is the conservative finite-difference WENO5 of Shu & Osher,
    fifth order in multi-D (dimension by dimension).

SourceFiles
    WENO5.C

\*---------------------------------------------------------------------------*/

#ifndef WENO5_H
#define WENO5_H

#include "upwind.H"

namespace Foam
{

class WENO5
:
    public upwind<scalar>
{
    void operator=(const WENO5&) = delete;

public:

    TypeName("WENO5");

    //- Jiang-Shu regularisation of the weights
    static const scalar eps;

    WENO5(const fvMesh& mesh, Istream& is)
    :
        upwind<scalar>(mesh, is)
    {}

    WENO5(const fvMesh& mesh, const surfaceScalarField& faceFlux, Istream& is)
    :
        upwind<scalar>(mesh, faceFlux, is)
    {}

    WENO5(const fvMesh& mesh, const surfaceScalarField& faceFlux)
    :
        upwind<scalar>(mesh, faceFlux)
    {}

    //- Face value from the upwind cell v3 (v1, v2 behind; v4, v5 ahead);
    //  has1 / has5: whether v1 / v5 exist, has2: whether v2 exists.
    static scalar faceValue
    (
        const scalar v1, const scalar v2, const scalar v3,
        const scalar v4, const scalar v5,
        const bool has1, const bool has2, const bool has5
    );

    //- The same with the full five-cell stencil (inline: most faces)
    static inline scalar fullStencilValue
    (
        const scalar v1, const scalar v2, const scalar v3,
        const scalar v4, const scalar v5
    );

    virtual bool corrected() const
    {
        return true;
    }

    virtual tmp<surfaceScalarField> correction
    (
        const volScalarField& vf
    ) const;

    //- The upwind and the WENO5 fluxes of vf in one pass over the stencils:
    //  phiLow = phi vf_upwind, phiHigh = phi vf_WENO5 at every face (on a
    //  patch without a stencil both are phi times the patch value), phi
    //  being the scheme's face flux. The same face values as
    //  interpolate() (upwind + correction), without its temporaries.
    void fluxes
    (
        const volScalarField& vf,
        surfaceScalarField& phiLow,
        surfaceScalarField& phiHigh
    ) const;
};

} // End namespace Foam


inline Foam::scalar Foam::WENO5::fullStencilValue
(
    const scalar v1, const scalar v2, const scalar v3,
    const scalar v4, const scalar v5
)
{
    // 6 q_k: the 1/6 goes into the one division below (a division by 6 is
    // not a multiplication in IEEE arithmetic, and divisions are slow)
    const scalar q0 = 2*v1 - 7*v2 + 11*v3;
    const scalar q1 = -v2 + 5*v3 + 2*v4;
    const scalar q2 = 2*v3 + 5*v4 - v5;

    const scalar b0 =
        (13.0/12.0)*sqr(v1 - 2*v2 + v3) + 0.25*sqr(v1 - 4*v2 + 3*v3);
    const scalar b1 =
        (13.0/12.0)*sqr(v2 - 2*v3 + v4) + 0.25*sqr(v2 - v4);
    const scalar b2 =
        (13.0/12.0)*sqr(v3 - 2*v4 + v5) + 0.25*sqr(3*v3 - 4*v4 + v5);

    // a_k = d_k/s_k, scaled by s0 s1 s2 so that one division remains (the
    // products stay within 1e-36 and 1e12 for volume fractions)
    const scalar s0 = sqr(eps + b0);
    const scalar s1 = sqr(eps + b1);
    const scalar s2 = sqr(eps + b2);
    const scalar a0 = 0.1*s1*s2;
    const scalar a1 = 0.6*s0*s2;
    const scalar a2 = 0.3*s0*s1;

    return (a0*q0 + a1*q1 + a2*q2)/(6*(a0 + a1 + a2));
}

#endif
