/*---------------------------------------------------------------------------*\
    proppant-harness: the concentration method's convective face fluxes
    (see convectiveFluxes.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "convectiveFluxes.H"
#include "WENO5.H"
#include "upwind.H"

Foam::tmp<Foam::surfaceInterpolationScheme<Foam::scalar>>
Foam::convectionInterpolation
(
    const fvMesh& mesh,
    const surfaceScalarField& phi,
    const word& name
)
{
    ITstream& is = mesh.divScheme(name);
    const word convection(is);
    if (convection != "Gauss")
    {
        FatalIOErrorInFunction(is)
            << "divSchemes " << name << ": '" << convection
            << "' is not supported; the concentration update needs a face"
            << " interpolation: Gauss <scheme>" << exit(FatalIOError);
    }
    return surfaceInterpolationScheme<scalar>::New(mesh, phi, is);
}


void Foam::convectiveFluxes
(
    const surfaceInterpolationScheme<scalar>& scheme,
    const surfaceScalarField& phi,
    const volScalarField& C,
    surfaceScalarField& phiHigh,
    surfaceScalarField* phiLow
)
{
    if (phiLow && isA<WENO5>(scheme))
    {
        refCast<const WENO5>(scheme).fluxes(C, *phiLow, phiHigh);
        return;
    }
    phiHigh = phi*scheme.interpolate(C);
    if (phiLow)
    {
        *phiLow = phi*upwind<scalar>(C.mesh(), phi).interpolate(C);
    }
}


// ************************************************************************* //
