/*---------------------------------------------------------------------------*\
    proppant-harness: registers the cachedDual averaging method (scalar and
    vector, the two types MP-PIC averages) in OpenFOAM's selection tables.
\*---------------------------------------------------------------------------*/

#include "cachedDual.H"

namespace Foam
{
    defineNamedTemplateTypeNameAndDebug(cachedDual<scalar>, 0);
    AveragingMethod<scalar>::adddictionaryConstructorToTable<cachedDual<scalar>>
        addCachedDualScalarConstructorToTable_;

    defineNamedTemplateTypeNameAndDebug(cachedDual<vector>, 0);
    AveragingMethod<vector>::adddictionaryConstructorToTable<cachedDual<vector>>
        addCachedDualVectorConstructorToTable_;
}
