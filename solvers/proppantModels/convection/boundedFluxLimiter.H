/*---------------------------------------------------------------------------*\
    proppant-harness: the global-bounds flux limiter of the concentration
    method.
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::limitFluxToBounds

Description
    Bound-preserving flux limiter for one explicit forward-Euler update
        C_new = C - dt/capacity sum_faces(flux)
    (a Zalesak flux-corrected-transport limiter toward the low-order flux
    with GLOBAL bounds [lower, upper], in the spirit of the parametrised
    maximum-principle-preserving limiter of Xu 2014 / Xiong, Qiu & Xu 2013).

    Argument. Write the high-order flux as F_H = F_L + A, with F_L the
    first-order upwind (monotone) flux. Under the upwind CFL condition the
    low-order update C_L stays in [lower, upper]. Per cell, P+ (P-) is the
    sum of the anti-diffusive contributions that raise (lower) C, and
    Q+ = upper - C_L >= 0, Q- = lower - C_L <= 0 the room left; then
    R+ = min(1, Q+/P+), R- = min(1, Q-/P-), and each face gets
    theta = min(R- of the cell it takes from, R+ of the cell it gives to),
    so no cell can leave [lower, upper]: C_new = C_L + (limited A) with the
    limited increments of a cell summing to at most Q+ and at least Q-.
    The flux stays conservative (one theta per face). Only the global
    bounds are enforced, not local extrema, so smooth extrema inside the
    bounds are not clipped and the order on smooth data is kept; the limiter
    acts only where the high-order update would leave [lower, upper].

    Each stage of SSP Runge-Kutta 3 is a forward-Euler step and the stages
    are convex combinations, so limiting each stage keeps the RK3 solution
    in the bounds (SSP coefficient 1: same CFL as forward-Euler upwind).

    Coupled (cyclic, processor) faces take R of the neighbour cell from the
    patch neighbour field.

SourceFiles
    boundedFluxLimiter.C

\*---------------------------------------------------------------------------*/

#ifndef boundedFluxLimiter_H
#define boundedFluxLimiter_H

#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "UPtrList.H"

namespace Foam
{

//- Replace phiHigh by phiLow + theta (phiHigh - phiLow), theta in [0, 1]
//  per face, so that the forward-Euler update of C (cell capacity: the
//  volume that multiplies dC/dt, e.g. V w/thickness) with time step dt stays
//  within [lower, upper]. Returns the number of faces whose limiting
//  changes C by more than 1e-12.
label limitFluxToBounds
(
    surfaceScalarField& phiHigh,
    const surfaceScalarField& phiLow,
    const volScalarField& C,
    const scalarField& capacity,
    const scalar dt,
    const scalar lower,
    const scalar upper
);

//- The same for the fields of several proppant classes and their total
//  Ctotal = sum C: one theta per face for all classes, the smallest of each
//  class's (within [0, upper]) and the total's (within [lower, upper], its
//  fluxes the sums of the classes'). A smaller theta on a face keeps every
//  bound a larger one kept (each cell's increments shrink toward the
//  low-order update), so every class and the total stay within theirs.
//  Returns the number of faces limited.
label limitFluxesToBounds
(
    PtrList<surfaceScalarField>& phiHigh,
    const PtrList<surfaceScalarField>& phiLow,
    const UPtrList<volScalarField>& C,
    const volScalarField& Ctotal,
    const scalarField& capacity,
    const scalar dt,
    const scalar lower,
    const scalar upper
);

} // End namespace Foam

#endif
