#include "common/app/control_panel.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

namespace shadelab {
namespace {

// One widget for one option value; returns true when the user changed it.
bool option_widget(const char* label, const OptionSpec& spec, OptionValue& value) {
  switch (spec.kind) {
    case OptionSpec::Kind::flag:
      return ImGui::Checkbox(label, &std::get<bool>(value));
    case OptionSpec::Kind::number: {
      auto number = static_cast<float>(std::get<double>(value));
      // A range over many orders of magnitude (a shininess up to 1e5) needs a logarithmic slider
      // and a practical end; typing a value (ctrl+click) still reaches the declared maximum.
      const bool wide = spec.maximum > 1000.0 && spec.minimum >= 0.0;
      const float top = static_cast<float>(wide ? std::min(spec.maximum, 1024.0) : spec.maximum);
      const bool changed =
          ImGui::SliderFloat(label, &number, static_cast<float>(spec.minimum), top, "%.3g",
                             wide ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
      if (changed) {
        value = std::clamp(static_cast<double>(number), spec.minimum, spec.maximum);
      }
      return changed;
    }
    case OptionSpec::Kind::color:
      return ImGui::ColorEdit3(label, glm::value_ptr(std::get<glm::vec3>(value)));
    case OptionSpec::Kind::choice: {
      auto& text = std::get<std::string>(value);
      bool changed = false;
      if (ImGui::BeginCombo(label, text.c_str())) {
        for (const std::string& choice : spec.choices) {
          if (ImGui::Selectable(choice.c_str(), choice == text)) {
            text = choice;
            changed = true;
          }
        }
        ImGui::EndCombo();
      }
      return changed;
    }
  }
  return false;
}

// The widgets of one object's or light's parameters, as its chapter declared them; `kind` is the
// light's type, for parameters only some types take. An optional number gets a checkbox.
void parameter_widgets(Options& parameters, const std::string& kind = {}) {
  const OptionSet* declared = parameters.declared();
  if (declared == nullptr) return;
  for (const OptionSpec& spec : declared->specs()) {
    const auto& only = spec.only_for;
    if (!only.empty() && std::find(only.begin(), only.end(), kind) == only.end()) continue;
    if (spec.optional) {
      bool given = parameters.has(spec.name);
      if (ImGui::Checkbox(("##has " + spec.name).c_str(), &given)) {
        if (given) {
          (void)parameters[spec.name];
        } else {
          parameters.erase(spec.name);
        }
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("give this light a %s", spec.name.c_str());
      ImGui::SameLine();
      if (!given) {
        ImGui::TextDisabled("%s: none", spec.name.c_str());
        continue;
      }
    }
    option_widget(spec.name.c_str(), spec, parameters[spec.name]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help.c_str());
  }
}

void options_section(const OptionSet& declared, View& view) {
  if (declared.specs().empty()) return;
  if (!ImGui::CollapsingHeader("Options", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (const OptionSpec& spec : declared.specs()) {
    OptionValue& value = view.options[spec.name];
    if (view.split && view.split->option == spec.name) {
      option_widget((spec.name + " (left)").c_str(), spec, view.split->left);
      option_widget((spec.name + " (right)").c_str(), spec, view.split->right);
    } else {
      option_widget(spec.name.c_str(), spec, value);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help.c_str());
  }
  // Any option can be compared: left half with one value, right half with another.
  const char* current = view.split ? view.split->option.c_str() : "(none)";
  if (ImGui::BeginCombo("side by side", current)) {
    if (ImGui::Selectable("(none)", !view.split)) view.split.reset();
    for (const OptionSpec& spec : declared.specs()) {
      if (ImGui::Selectable(spec.name.c_str(), view.split && view.split->option == spec.name)) {
        OptionValue other = spec.fallback;
        if (spec.kind == OptionSpec::Kind::flag) other = !std::get<bool>(view.options[spec.name]);
        if (spec.kind == OptionSpec::Kind::choice && spec.choices.size() > 1) {
          other = spec.choices[view.options[spec.name] == OptionValue(spec.choices[0]) ? 1U : 0U];
        }
        view.split = Split{spec.name, view.options[spec.name], other};
      }
    }
    ImGui::EndCombo();
  }
}

void lights_section(View& view) {
  if (view.lights.empty() || !ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
    return;
  }
  static const char* const kTypeNames[] = {"directional", "point", "spot"};
  for (std::size_t i = 0; i < view.lights.size(); ++i) {
    LightSpec& light = view.lights[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("light %zu: %s", i, kTypeNames[static_cast<int>(light.type)]);
    ImGui::ColorEdit3("color", glm::value_ptr(light.color));
    ImGui::SliderFloat("intensity", &light.intensity, 0.0F, 4.0F);
    if (light.type != LightType::point &&
        ImGui::SliderFloat3("direction", glm::value_ptr(light.direction), -1.0F, 1.0F) &&
        glm::length(light.direction) > 1e-3F) {
      light.direction = glm::normalize(light.direction);
    }
    if (light.type != LightType::directional) {
      ImGui::DragFloat3("position", glm::value_ptr(light.position), 0.05F);
    }
    parameter_widgets(light.parameters, kTypeNames[static_cast<int>(light.type)]);
    ImGui::PopID();
  }
}

void objects_section(Scene& scene) {
  if (!ImGui::CollapsingHeader("Materials")) return;
  for (std::size_t i = 0; i < scene.view.objects.size(); ++i) {
    ObjectSpec& spec = scene.view.objects[i];
    ImGui::PushID(static_cast<int>(i) + 1000);
    ImGui::Text("object %zu: %s", i, spec.mesh.c_str());
    ImGui::ColorEdit3("color", glm::value_ptr(spec.color));
    parameter_widgets(spec.parameters);
    ImGui::PopID();
  }
}

}  // namespace

PanelRequests draw_control_panel(Lesson& lesson, const ViewSchema& schema, Scene& scene,
                                 const std::string& shader_error, const std::string& status) {
  PanelRequests requests;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("shadelab");
  ImGui::TextUnformatted(status.c_str());
  if (!shader_error.empty()) {
    // A broken edit keeps the last good program on screen; say so, with the compiler's words.
    ImGui::TextColored(ImVec4(1.0F, 0.4F, 0.4F, 1.0F), "Shader error (showing last good):");
    ImGui::TextWrapped("%s", shader_error.c_str());
  }
  options_section(schema.options, scene.view);
  lights_section(scene.view);
  objects_section(scene);
  lesson.panel(scene);
  requests.reset_camera = ImGui::Button("Reset camera");
  ImGui::SameLine();
  requests.screenshot = ImGui::Button("Screenshot (S)");
  ImGui::SameLine();
  requests.save_view = ImGui::Button("Save view");
  ImGui::End();
  return requests;
}

}  // namespace shadelab
