/*---------------------------------------------------------------------------*\
    proppant-harness: cloud function object escapedMass.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::EscapedMass

Description
    The proppant mass that has left through the listed patches: every parcel
    that reaches one of them adds nParticle*mass, when it arrives (before
    the patch interaction removes it). fracturePICFoam writes the total into
    its balance file (massEscaped), so that massInSlot + massEscaped =
    massInjected can be checked there instead of from the cloud's log.

    List the patches whose interaction is escape: a parcel that reaches a
    listed patch is counted whatever the patch then does with it. Processor
    patches are never counted (a parcel crossing one stays in the domain);
    the total is summed over the processors. It is kept in the cloud's
    output properties at write times, so a restarted run continues it.

Usage (kinematicCloudProperties)
    cloudFunctions
    {
        escapedMass
        {
            type        escapedMass;
            patches     (outlet);     // () for a closed slot
        }
    }

SourceFiles
    EscapedMass.C

\*---------------------------------------------------------------------------*/

#ifndef EscapedMass_H
#define EscapedMass_H

#include "CloudFunctionObject.H"
#include "HashSet.H"

namespace Foam
{

template<class CloudType>
class EscapedMass
:
    public CloudFunctionObject<CloudType>
{
    //- Indices of the listed patches
    labelHashSet patches_;

    //- Escaped before this run started (from the cloud's properties)
    scalar earlierMass_;

    //- Escaped through this processor's patches in this run [kg]
    scalar localMass_;

    //- Keep the total in the cloud's output properties
    virtual void write();

public:

    TypeName("escapedMass");

    EscapedMass
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    );

    EscapedMass(const EscapedMass<CloudType>& em);

    virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
    {
        return autoPtr<CloudFunctionObject<CloudType>>
        (
            new EscapedMass<CloudType>(*this)
        );
    }

    virtual ~EscapedMass() = default;

    //- Count the parcel if the patch is a listed one
    virtual void postPatch
    (
        const typename CloudType::parcelType& p,
        const polyPatch& pp,
        bool& keepParticle
    );

    //- Proppant mass escaped since the start of the simulation [kg], summed
    //  over the processors (every processor must call it)
    scalar massEscaped() const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "EscapedMass.C"
#endif

#endif
