#pragma once
// A model's options, for the model the arguments name: --system, --model FILE and one option per
// parameter of S (the single options override the file), and the first line of a report.
#include "options.hpp"

#include "escapade/io/model_json.hpp"
#include "escapade/io/text.hpp"
#include "escapade/models/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace escapade::cli {

// The option setting parameter i of the model.
template <class S>
void add_parameter(CLI::App& app, const std::string& names, S& model, std::size_t i, const std::string& help) {
  if constexpr (is_runtime_model<S>) {
    app.add_option_function<double>(names, [&model, i](double value) { set_parameter_value(model, i, value); }, help)
        ->check(finite_number());
  } else {
    add_number(app, names, model.*S::parameters[i].member, help);
  }
}

// --system, --model FILE (its JSON from `file`, read once) and one option per parameter of S; the
// single options override the file. A run-time model's equations come from the file, read here
// first: its parameters are the options.
template <class S>
void add_model_options(CLI::App& app, S& model, const ModelFile& file) {
  if constexpr (is_function_model<S>::value) {
    throw std::invalid_argument(std::string(S::kind) + " is a model from a Python function: run it from Python "
                                "(escapade.python_model)");
  } else if constexpr (is_runtime_model<S>) {
    if (file.path.empty())
      throw std::invalid_argument(std::string(S::kind) + " is a run-time model: give its equations with --model FILE");
    model = model_from_json<S>(file.read(file.path), quote_for_message(file.path, 200));
  }
  app.add_option("--system")
      ->description("the model: " + model_kinds() + " (default duffing)")
      ->check(CLI::IsMember([] {
        std::vector<std::string> kinds;
        for_each_model([&](auto tag) { kinds.push_back(decltype(tag)::type::kind); });
        return kinds;
      }()));
  // First, so that the file's values are set before the single-parameter options override them.
  app.add_option_function<std::string>(
         "--model",
         [&model, &file](const std::string& path) {
           try {
             model = model_from_json<S>(file.read(path), quote_for_message(path, 200), model, true);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--model", e.what());
           }
         },
         "JSON with the model (any escapade output, or sysid's); the options below override it");
  for (std::size_t i = 0; i < parameter_count(model); ++i) {
    const ParameterInfo p = parameter_info(model, i);
    const std::string name = p.name;
    std::string hyphenated = name;  // tau_c is also --tau-c, as every other option is spelled
    std::replace(hyphenated.begin(), hyphenated.end(), '_', '-');
    const std::string names = name == "F" ? "-F,--forcing,--F" : "--" + name + (hyphenated != name ? ",--" + hyphenated : "");
    add_parameter(app, names, model, i, p.help);
  }
}

// "kind: eta = 0.009, alpha = 1, ..." for the first line of a command's report.
template <class S>
std::string describe(const S& model) {
  std::string out = std::string(S::kind) + ":";
  for (std::size_t i = 0; i < parameter_count(model); ++i) {
    char value[96];
    std::snprintf(value, sizeof value, "%s %s = %g", i ? "," : "", parameter_info(model, i).name.c_str(), parameter_value(model, i));
    out += value;
  }
  return out;
}

}  // namespace escapade::cli
