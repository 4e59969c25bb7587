#include "settings.h"

#include "numbertext.h"

namespace pipestep {

std::string operationName(OperationKind kind)
{
    switch (kind) {
    case OperationKind::Translate:
        return "translate";
    case OperationKind::Scale:
        return "scale";
    case OperationKind::RotateX:
        return "rotate-x";
    case OperationKind::RotateY:
        return "rotate-y";
    case OperationKind::RotateZ:
        return "rotate-z";
    }
    return "?";
}

std::string operationText(const Operation& op)
{
    if (op.kind == OperationKind::Translate || op.kind == OperationKind::Scale)
        return operationName(op.kind) + " " + numberText(op.amount.x) + ", " +
               numberText(op.amount.y) + ", " + numberText(op.amount.z);
    return operationName(op.kind) + " " + numberText(op.degrees);
}

std::string shadingName(Shading shading)
{
    switch (shading) {
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    case Shading::Phong:
        return "phong";
    }
    return "?";
}

std::optional<Shading> shadingFromName(const std::string& name)
{
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        if (shadingName(s) == name)
            return s;
    return std::nullopt;
}

} // namespace pipestep
