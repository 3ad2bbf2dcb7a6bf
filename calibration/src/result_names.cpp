// The words a calibration's result is written in: its status, each verdict's settlement, the
// parameters, the ends of a bound, why the campaign stopped. The codes are the contract (the
// store, the API and the page read them); sentences are made elsewhere (explanation.cpp).

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration {

std::string_view toString(CalibrationStatus status) {
    switch (status) {
        case CalibrationStatus::Converged:
            return "converged";
        case CalibrationStatus::Infeasible:
            return "infeasible";
        case CalibrationStatus::Unsettled:
            return "unsettled";
        case CalibrationStatus::BudgetExhausted:
            return "budget_exhausted";
        case CalibrationStatus::Cancelled:
            return "cancelled";
        case CalibrationStatus::Unmeasurable:
            return "unmeasurable";
    }
    return "unknown";
}

std::string_view toString(ModulusDefinition definition) {
    switch (definition) {
        case ModulusDefinition::Secant50:
            return "E50";
        case ModulusDefinition::Initial:
            return "initial";
        case ModulusDefinition::UnloadReload:
            return "E_ur";
    }
    return "unknown";
}

std::string_view toString(FrictionDefinition definition) {
    switch (definition) {
        case FrictionDefinition::FittedPeak:
            return "fitted_peak";
        case FrictionDefinition::MeasuredPeak:
            return "measured_peak";
        case FrictionDefinition::Residual:
            return "residual";
    }
    return "unknown";
}

std::string_view toString(PoissonDefinition definition) {
    switch (definition) {
        case PoissonDefinition::Initial:
            return "initial";
        case PoissonDefinition::Secant50:
            return "secant50";
        case PoissonDefinition::UnloadReload:
            return "unload_reload";
    }
    return "unknown";
}

std::string_view toString(Settlement settlement) {
    switch (settlement) {
        case Settlement::Within:
            return "within";
        case Settlement::Outside:
            return "outside";
        case Settlement::Unsettled:
            return "unsettled";
    }
    return "unknown";
}

std::string_view toString(Parameter parameter) {
    switch (parameter) {
        case Parameter::Friction:
            return "friction_deg";
        case Parameter::Modulus:
            return "E_MPa";
        case Parameter::Poisson:
            return "poisson";
        case Parameter::Rolling:
            return "rolling_resistance";
    }
    return "unknown";
}

std::string_view toString(BoundsRemedy::End end) {
    switch (end) {
        case BoundsRemedy::End::Lower:
            return "lower";
        case BoundsRemedy::End::Upper:
            return "upper";
        case BoundsRemedy::End::Either:
            return "either";
    }
    return "unknown";
}

std::string_view toString(StopReason reason) {
    switch (reason) {
        case StopReason::Converged:
            return "converged";
        case StopReason::RunBudget:
            return "run_budget";
        case StopReason::TimeBudget:
            return "time_budget";
        case StopReason::Settled:
            return "settled";
        case StopReason::IterationLimit:
            return "iteration_limit";
        case StopReason::Cancelled:
            return "cancelled";
        case StopReason::LaboratoryFailed:
            return "laboratory_failed";
        case StopReason::DefinitionNotMeasured:
            return "definition_not_measured";
    }
    return "unknown";
}

}  // namespace graincal::calibration
