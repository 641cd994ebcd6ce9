/*---------------------------------------------------------------------------*\
    proppant-harness: the concentration method's convective face fluxes.
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::convectiveFluxes

Description
    The face fluxes of a transported field C for a face flux phi, as the
    explicit update and the bounded-flux limiter use them:
        phiHigh = phi C_f     (C_f from the scheme of fvSchemes div(phiS,C))
        phiLow  = phi C_up    (first-order upwind, the limiter's fallback)
    The scheme is selected once (convectionInterpolation) and reused every
    stage; WENO5 gives both fluxes in one pass over its stencils, any other
    scheme goes through its interpolate() and upwind's.

SourceFiles
    convectiveFluxes.C

\*---------------------------------------------------------------------------*/

#ifndef convectiveFluxes_H
#define convectiveFluxes_H

#include "surfaceInterpolationScheme.H"
#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

//- The face interpolation of the `Gauss <scheme>` entry `name` of
//  fvSchemes' divSchemes, for the face flux phi.
tmp<surfaceInterpolationScheme<scalar>> convectionInterpolation
(
    const fvMesh& mesh,
    const surfaceScalarField& phi,
    const word& name
);

//- phiHigh = phi C_f of scheme (whose face flux is phi) and, unless
//  phiLow is null, phiLow = phi C_upwind.
void convectiveFluxes
(
    const surfaceInterpolationScheme<scalar>& scheme,
    const surfaceScalarField& phi,
    const volScalarField& C,
    surfaceScalarField& phiHigh,
    surfaceScalarField* phiLow
);

} // End namespace Foam

#endif

// ************************************************************************* //
