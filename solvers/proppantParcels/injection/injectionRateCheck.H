/*---------------------------------------------------------------------------*\
    proppant-harness: the start-up check of the MP-PIC injection rates.
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::checkInjectionRates

Description
    Each patch injection must put in the proppant its inlet's slurry flow
    carries: rate = Q C within 1 %, Q the flow of the fluid velocity's
    boundary condition through the patch (-sum U.Sf; at an inlet the fluid
    and the parcels move at the slurry speed), C the inlet's concentration
    (caseParameters inletConcentration for patchInjection, the model's own
    for portInjection). The rates are written in several dictionaries
    (0/U, constant/kinematicCloudProperties, caseParameters); an edit of
    one without the others would inject the wrong proppant while the fluid
    is right, and nothing else would notice. Checked at the start time.

    patchInjection's rate: parcelsPerSecond (which it truncates to a whole
    number) x nParticle x pi/6 d^3. portInjection's: flowRate x
    concentration.

\*---------------------------------------------------------------------------*/

#ifndef injectionRateCheck_H
#define injectionRateCheck_H

#include "slotAperture.H"
#include "PortInjection.H"
#include "volFields.H"
#include "mathematicalConstants.H"

namespace Foam
{

template<class CloudType>
void checkInjectionRates
(
    CloudType& cloud,
    const volVectorField& U,
    const dictionary& caseParameters,
    const scalar tolerance = 0.01
)
{
    typedef typename CloudType::kinematicCloudType kinematicType;
    const scalar t = U.time().value();
    const fvMesh& mesh = U.mesh();

    forAll(cloud.injectors(), i)
    {
        const InjectionModel<kinematicType>& model = cloud.injectors()[i];
        const dictionary& coeffs = model.coeffDict();
        const word& type = model.modelType();
        if (type != "patchInjection" && type != "portInjection")
        {
            continue;
        }
        const label patchi = mesh.boundaryMesh().findPatchID
        (
            coeffs.get<word>("patch")
        );
        if (patchi < 0)
        {
            continue;  // the injection model itself reports the missing patch
        }
        // The gap's flow: the mesh flux times w/aperture (slotAperture), of
        // the boundary condition evaluated now. The value read with a
        // written time is that of the time the run wrote (a time that went
        // on: a re-split), which at a schedule's step can lie on the other
        // side of it (6 - 2e-14 s against 6 s).
        tmp<fvPatchVectorField> inlet(U.boundaryField()[patchi].clone());
        inlet.ref().evaluate();
        const scalar flow = -gSum
        (
            (inlet() & mesh.Sf().boundaryField()[patchi])
           *slotAperture::New(mesh).ratioFace().boundaryField()[patchi]
        );

        scalar rate = 0, concentration = 0;
        const PortInjection<kinematicType>* port =
            dynamic_cast<const PortInjection<kinematicType>*>(&model);
        if (port)
        {
            rate = port->flowRate(t)*port->concentration(t);
            concentration = port->concentration(t);
        }
        else
        {
            const dictionary& size = coeffs.subDict("sizeDistribution");
            const scalar d =
                size.subDict(size.get<word>("type") + "Distribution")
               .get<scalar>("value");
            rate =
                label(coeffs.get<scalar>("parcelsPerSecond"))
               *coeffs.get<scalar>("nParticle")
               *constant::mathematical::pi/6*pow3(d);
            concentration = caseParameters.get<scalar>("inletConcentration");
        }
        const scalar expected = flow*concentration;
        if (mag(rate - expected) > tolerance*max(mag(expected), VSMALL))
        {
            FatalErrorInFunction
                << "injection model " << model.modelName() << " (" << type
                << ") puts in " << rate << " m^3/s of proppant, but the slurry "
                << "flow of U through patch " << mesh.boundary()[patchi].name()
                << " (" << flow << " m^3/s) at concentration " << concentration
                << " carries " << expected << " m^3/s (tolerance "
                << 100*tolerance << " %): make 0/U, constant/"
                << "kinematicCloudProperties and constant/caseParameters agree"
                << exit(FatalError);
        }
        Info<< "Injection " << model.modelName() << ": " << rate
            << " m^3/s of proppant = slurry flow " << flow << " m^3/s x "
            << concentration << nl;
    }
}

} // End namespace Foam

#endif
