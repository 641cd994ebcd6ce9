/*---------------------------------------------------------------------------*\
    proppant-harness: WENO5 face interpolation (see WENO5.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WENO5.H"
#include "WENO5Stencil.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(WENO5, 0);

    surfaceInterpolationScheme<scalar>::addMeshConstructorToTable<WENO5>
        addWENO5scalarMeshConstructorToTable_;

    surfaceInterpolationScheme<scalar>::addMeshFluxConstructorToTable<WENO5>
        addWENO5scalarMeshFluxConstructorToTable_;
}

const Foam::scalar Foam::WENO5::eps = 1e-6;


Foam::scalar Foam::WENO5::faceValue
(
    const scalar v1, const scalar v2, const scalar v3,
    const scalar v4, const scalar v5,
    const bool has1, const bool has2, const bool has5
)
{
    if (!has2)
    {
        return v3;
    }
    if (!has1 || !has5)
    {
        // WENO3: stencils {i-1, i} and {i, i+1}
        const scalar q0 = 1.5*v3 - 0.5*v2;
        const scalar q1 = 0.5*(v3 + v4);
        // a_k = d_k/s_k, scaled by s0 s1 so that one division remains
        const scalar s0 = sqr(eps + sqr(v3 - v2));
        const scalar s1 = sqr(eps + sqr(v4 - v3));
        const scalar a0 = (1.0/3.0)*s1;
        const scalar a1 = (2.0/3.0)*s0;
        return (a0*q0 + a1*q1)/(a0 + a1);
    }

    const scalar q0 = (2*v1 - 7*v2 + 11*v3)/6.0;
    const scalar q1 = (-v2 + 5*v3 + 2*v4)/6.0;
    const scalar q2 = (2*v3 + 5*v4 - v5)/6.0;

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

    return (a0*q0 + a1*q1 + a2*q2)/(a0 + a1 + a2);
}


Foam::tmp<Foam::surfaceScalarField>
Foam::WENO5::correction(const volScalarField& vf) const
{
    const fvMesh& mesh = this->mesh();
    const WENO5Stencil& stencil = WENO5Stencil::New(mesh);
    const surfaceScalarField& phi = this->faceFlux_;

    tmp<surfaceScalarField> tcorr
    (
        new surfaceScalarField
        (
            IOobject
            (
                "WENO5::correction(" + vf.name() + ')',
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensioned<scalar>(vf.dimensions(), Zero)
        )
    );
    surfaceScalarField& corr = tcorr.ref();

    // The cell values, followed in a decomposed run by the halo the
    // stencils reach across processor patches
    const tmp<scalarField> tC = stencil.withHalo(vf.primitiveField());
    const scalarField& C = tC();
    auto value = [&C](const label c) { return c >= 0 ? C[c] : 0.0; };

    // Face value from the side of the flux: P-2 P-1 P | N N+1 N+2 (s holds
    // P-2, P-1, N+1, N+2); against the flux the stencil is mirrored.
    auto faceCorrection = [&]
    (
        const scalar flux, const label P, const label N,
        const WENO5Stencil::faceStencil& s
    )
    {
        if (flux >= 0)  // upwind's pos0 weights
        {
            return faceValue
            (
                value(s[0]), value(s[1]), C[P], C[N], value(s[2]),
                s[0] >= 0, s[1] >= 0, s[2] >= 0
            ) - C[P];
        }
        return faceValue
        (
            value(s[3]), value(s[2]), C[N], C[P], value(s[1]),
            s[3] >= 0, s[2] >= 0, s[1] >= 0
        ) - C[N];
    };

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const List<WENO5Stencil::faceStencil>& sI = stencil.internal();
    scalarField& corrI = corr.primitiveFieldRef();
    const scalarField& phiI = phi.primitiveField();
    forAll(corrI, facei)
    {
        corrI[facei] =
            faceCorrection(phiI[facei], own[facei], nei[facei], sI[facei]);
    }

    // Cyclic and processor patches carry the stencil across the seam; other
    // boundary faces keep the patch value (no correction). Both sides of a
    // processor face compute the same face value from the same five cells.
    surfaceScalarField::Boundary& corrB = corr.boundaryFieldRef();
    forAll(corrB, patchi)
    {
        const List<WENO5Stencil::faceStencil>& sP = stencil.patch(patchi);
        if (sP.empty())
        {
            continue;
        }
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const labelList& nbrCells = stencil.patchNeighbourCells(patchi);
        const scalarField& phiP = phi.boundaryField()[patchi];
        scalarField& cP = corrB[patchi];
        forAll(cP, i)
        {
            cP[i] = faceCorrection(phiP[i], faceCells[i], nbrCells[i], sP[i]);
        }
    }

    return tcorr;
}
