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

    return fullStencilValue(v1, v2, v3, v4, v5);
}


namespace
{

// The WENO5 face value of every face a stencil reaches, from the side of
// the flux: P-2 P-1 P | N N+1 N+2 (s holds P-2, P-1, N+1, N+2); against
// the flux the stencil is mirrored. C holds the cell values followed by the
// halo. visit(patchi, i, upwind value, WENO5 value), patchi -1 for internal
// faces; cyclic and processor patches carry the stencil across the seam
// (both sides of a processor face compute the same value from the same five
// cells), other patches have no stencil and are not visited.
template<class Visit>
void visitFaceValues
(
    const Foam::fvMesh& mesh,
    const Foam::WENO5Stencil& stencil,
    const Foam::surfaceScalarField& phi,
    const Foam::scalarField& C,
    Visit&& visit
)
{
    using namespace Foam;
    auto value = [&C](const label c) { return c >= 0 ? C[c] : 0.0; };
    auto faceValue = [&]
    (
        const scalar flux, const label P, const label N,
        const WENO5Stencil::faceStencil& s
    )
    {
        if (flux >= 0)  // upwind's pos0 weights
        {
            return WENO5::faceValue
            (
                value(s[0]), value(s[1]), C[P], C[N], value(s[2]),
                s[0] >= 0, s[1] >= 0, s[2] >= 0
            );
        }
        return WENO5::faceValue
        (
            value(s[3]), value(s[2]), C[N], C[P], value(s[1]),
            s[3] >= 0, s[2] >= 0, s[1] >= 0
        );
    };

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const List<WENO5Stencil::faceStencil>& sI = stencil.internal();
    const scalarField& phiI = phi.primitiveField();
    forAll(sI, facei)
    {
        const scalar f = phiI[facei];
        const label P = own[facei];
        const label N = nei[facei];
        const WENO5Stencil::faceStencil& s = sI[facei];
        // The stencil from the upwind side (mirrored against the flux)
        const bool fromOwner = f >= 0;
        const label up = fromOwner ? P : N;
        const label down = fromOwner ? N : P;
        const label far = fromOwner ? s[0] : s[3];
        const label behind = fromOwner ? s[1] : s[2];
        const label ahead = fromOwner ? s[2] : s[1];
        // Most faces have the whole stencil: one call site, so that the
        // compiler inlines it and overlaps consecutive faces
        if (far >= 0 && behind >= 0 && ahead >= 0)
        {
            visit
            (
                -1, facei, C[up],
                WENO5::fullStencilValue(C[far], C[behind], C[up], C[down], C[ahead])
            );
        }
        else
        {
            visit(-1, facei, C[up], faceValue(f, P, N, s));
        }
    }

    forAll(mesh.boundary(), patchi)
    {
        const List<WENO5Stencil::faceStencil>& sP = stencil.patch(patchi);
        if (sP.empty())
        {
            continue;
        }
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const labelList& nbrCells = stencil.patchNeighbourCells(patchi);
        const scalarField& phiP = phi.boundaryField()[patchi];
        forAll(sP, i)
        {
            const scalar f = phiP[i];
            const label P = faceCells[i];
            const label N = nbrCells[i];
            visit(patchi, i, f >= 0 ? C[P] : C[N], faceValue(f, P, N, sP[i]));
        }
    }
}

} // End anonymous namespace


Foam::tmp<Foam::surfaceScalarField>
Foam::WENO5::correction(const volScalarField& vf) const
{
    const fvMesh& mesh = this->mesh();
    const WENO5Stencil& stencil = WENO5Stencil::New(mesh);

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
    scalarField& corrI = corr.primitiveFieldRef();
    surfaceScalarField::Boundary& corrB = corr.boundaryFieldRef();

    const tmp<scalarField> tC = stencil.withHalo(vf.primitiveField());
    visitFaceValues
    (
        mesh, stencil, this->faceFlux_, tC(),
        [&](const label patchi, const label i, const scalar up, const scalar v)
        {
            (patchi < 0 ? corrI[i] : corrB[patchi][i]) = v - up;
        }
    );
    return tcorr;
}


void Foam::WENO5::fluxes
(
    const volScalarField& vf,
    surfaceScalarField& phiLow,
    surfaceScalarField& phiHigh
) const
{
    const fvMesh& mesh = this->mesh();
    const WENO5Stencil& stencil = WENO5Stencil::New(mesh);
    const surfaceScalarField& phi = this->faceFlux_;

    scalarField& lowI = phiLow.primitiveFieldRef();
    scalarField& highI = phiHigh.primitiveFieldRef();
    surfaceScalarField::Boundary& lowB = phiLow.boundaryFieldRef();
    surfaceScalarField::Boundary& highB = phiHigh.boundaryFieldRef();
    forAll(lowB, patchi)
    {
        if (stencil.patch(patchi).empty())
        {
            lowB[patchi] = phi.boundaryField()[patchi]*vf.boundaryField()[patchi];
            highB[patchi] = lowB[patchi];
        }
    }

    const tmp<scalarField> tC = stencil.withHalo(vf.primitiveField());
    const scalarField& phiI = phi.primitiveField();
    visitFaceValues
    (
        mesh, stencil, phi, tC(),
        [&](const label patchi, const label i, const scalar up, const scalar v)
        {
            if (patchi < 0)
            {
                lowI[i] = phiI[i]*up;
                highI[i] = phiI[i]*v;
            }
            else
            {
                const scalar f = phi.boundaryField()[patchi][i];
                lowB[patchi][i] = f*up;
                highB[patchi][i] = f*v;
            }
        }
    );
}
