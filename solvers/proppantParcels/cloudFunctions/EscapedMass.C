/*---------------------------------------------------------------------------*\
    proppant-harness: cloud function object escapedMass (see EscapedMass.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "EscapedMass.H"
#include "processorPolyPatch.H"

template<class CloudType>
Foam::EscapedMass<CloudType>::EscapedMass
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    patches_(),
    earlierMass_(0),
    localMass_(0)
{
    const polyBoundaryMesh& bm = owner.mesh().boundaryMesh();
    for (const word& name : this->coeffDict().template get<wordList>("patches"))
    {
        const label patchi = bm.findPatchID(name);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "escapedMass: the mesh has no patch " << name
                << "; its patches: " << bm.names() << exit(FatalIOError);
        }
        patches_.insert(patchi);
    }
    this->getModelProperty("massEscaped", earlierMass_);
}


template<class CloudType>
Foam::EscapedMass<CloudType>::EscapedMass(const EscapedMass<CloudType>& em)
:
    CloudFunctionObject<CloudType>(em),
    patches_(em.patches_),
    earlierMass_(em.earlierMass_),
    localMass_(em.localMass_)
{}


template<class CloudType>
void Foam::EscapedMass<CloudType>::write()
{
    this->setModelProperty("massEscaped", massEscaped());
}


template<class CloudType>
void Foam::EscapedMass<CloudType>::postPatch
(
    const typename CloudType::parcelType& p,
    const polyPatch& pp,
    bool&
)
{
    if (!isA<processorPolyPatch>(pp) && patches_.found(pp.index()))
    {
        localMass_ += p.nParticle()*p.mass();
    }
}


template<class CloudType>
Foam::scalar Foam::EscapedMass<CloudType>::massEscaped() const
{
    return earlierMass_ + returnReduce(localMass_, sumOp<scalar>());
}


// ************************************************************************* //
