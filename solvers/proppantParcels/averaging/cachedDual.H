/*---------------------------------------------------------------------------*\
    proppant-harness: MP-PIC averaging method cachedDual.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cachedDual

Description
    OpenFOAM's dual averaging (AveragingMethods::Dual, `dual`), unchanged,
    except how an object starts: copied from the mesh's prototype
    (dualAveragingPrototype) instead of recomputing the mesh's point volumes.
    Everything else is Dual's own code, so the fields and parcels equal
    those of `dual` to the last digit.

    Select it in constant/kinematicCloudProperties:
        solution { averagingMethod cachedDual; }

\*---------------------------------------------------------------------------*/

#ifndef cachedDual_H
#define cachedDual_H

#include "dualAveragingPrototype.H"

namespace Foam
{

template<class Type>
class cachedDual
:
    public AveragingMethods::Dual<Type>
{
public:

    TypeName("cachedDual");

    //- The selection-table constructor: a copy of the prototype, with the
    //  name, instance and registration Dual's own constructor would take
    //  from io (the cloud's packing, damping and isotropy models look the
    //  averages up by name). dict is not used: Dual reads nothing from it.
    cachedDual(const IOobject& io, const dictionary&, const fvMesh& mesh)
    :
        AveragingMethods::Dual<Type>
        (
            dualAveragingPrototype<Type>::New(mesh).dual()
        )
    {
        this->rename(io.name());
        this->instance() = io.instance();
        if (io.registerObject())
        {
            this->checkIn();
        }
    }

    cachedDual(const cachedDual<Type>& am)
    :
        AveragingMethods::Dual<Type>(am)
    {}

    virtual autoPtr<AveragingMethod<Type>> clone() const
    {
        return autoPtr<AveragingMethod<Type>>(new cachedDual<Type>(*this));
    }

    virtual ~cachedDual() = default;
};

} // End namespace Foam

#endif
