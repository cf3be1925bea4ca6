#include "common/app/control_panel.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace shadelab {
namespace {

// "blinn_exponent" as a person writes it: "blinn exponent".
std::string readable(const std::string& key) {
  std::string text = key;
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

// A declared option or parameter: its readable name on a line of its own (so that a narrow
// panel never cuts it), the widget across the panel, and its description under it.
bool labelled_widget(const std::string& label, const OptionSpec& spec, OptionValue& value,
                     bool describe = true);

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
      // A map that names an image file shows the file's name; choosing a built-in replaces it.
      const auto* map = std::get_if<MapFile>(&value);
      const std::string shown =
          map != nullptr ? map->path.filename().string() : std::get<std::string>(value);
      bool changed = false;
      if (ImGui::BeginCombo(label, shown.c_str())) {
        for (const std::string& choice : spec.choices) {
          if (ImGui::Selectable(choice.c_str(), choice == shown && map == nullptr)) {
            value = choice;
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
// light's type, for parameters only some types take. An optional number gets a checkbox. The
// descriptions are written out for the first object or light only (then they are tooltips).
void parameter_widgets(Options& parameters, const std::string& kind, bool describe) {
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
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help.c_str());
      ImGui::SameLine();
      if (!given) {
        ImGui::TextDisabled("%s: none", readable(spec.name).c_str());
        continue;
      }
      ImGui::TextDisabled("(has a %s)", readable(spec.name).c_str());
    }
    labelled_widget(readable(spec.name), spec, parameters[spec.name], describe);
  }
}

bool labelled_widget(const std::string& label, const OptionSpec& spec, OptionValue& value,
                     bool describe) {
  ImGui::TextUnformatted(label.c_str());
  ImGui::PushItemWidth(-1.0F);
  const bool changed = option_widget(("##" + label).c_str(), spec, value);
  ImGui::PopItemWidth();
  if (ImGui::IsItemHovered() && !spec.help.empty()) ImGui::SetTooltip("%s", spec.help.c_str());
  if (describe && !spec.help.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", spec.help.c_str());
    ImGui::PopStyleColor();
  }
  return changed;
}

void options_section(const OptionSet& declared, View& view) {
  if (declared.specs().empty()) return;
  if (!ImGui::CollapsingHeader("Options", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (const OptionSpec& spec : declared.specs()) {
    OptionValue& value = view.options[spec.name];
    if (view.split && view.split->option == spec.name) {
      labelled_widget(readable(spec.name) + " (left half)", spec, view.split->left);
      labelled_widget(readable(spec.name) + " (right half)", spec, view.split->right);
    } else {
      labelled_widget(readable(spec.name), spec, value);
    }
  }
  // Any option can be compared: left half with one value, right half with another.
  const char* current = view.split ? view.split->option.c_str() : "(none)";
  ImGui::TextUnformatted("side by side (left | right)");
  ImGui::PushItemWidth(-1.0F);
  const bool open = ImGui::BeginCombo("##side by side", current);
  ImGui::PopItemWidth();
  if (open) {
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
    ImGui::Separator();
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
    parameter_widgets(light.parameters, kTypeNames[static_cast<int>(light.type)], i == 0);
    ImGui::PopID();
  }
}

void objects_section(Scene& scene) {
  // Open: the material is what a student changes most (a shininess, a roughness).
  if (!ImGui::CollapsingHeader("Materials", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (std::size_t i = 0; i < scene.view.objects.size(); ++i) {
    ObjectSpec& spec = scene.view.objects[i];
    ImGui::PushID(static_cast<int>(i) + 1000);
    ImGui::Separator();
    // An OBJ file's materials are objects of their own: the material names which.
    if (spec.material.empty()) {
      ImGui::Text("object %zu: %s", i, spec.mesh.c_str());
    } else {
      ImGui::Text("object %zu: %s, material %s", i, spec.obj_path.filename().c_str(),
                  spec.material.c_str());
    }
    ImGui::ColorEdit3("color", glm::value_ptr(spec.color));
    parameter_widgets(spec.parameters, {}, i == 0);
    ImGui::PopID();
  }
}

}  // namespace

std::string frame_time_line(const PanelStatus& status, std::size_t lights) {
  std::array<char, 96> text{};
  // While the scene moves, no full-size render is timed: the figure is the last still scene's.
  const std::string of = status.frames_timed > 0
                             ? "median of " + std::to_string(status.frames_timed)
                             : std::string("last still frame");
  std::snprintf(text.data(), text.size(), "%.1f ms a frame (%s), %zu light%s", status.frame_ms,
                of.c_str(), lights, lights == 1 ? "" : "s");
  return text.data();
}

std::string window_time_line(const PanelStatus& status) {
  std::array<char, 96> text{};
  const int divisor = status.preview_enabled ? status.preview_divisor : 1;
  const std::string moving = divisor > 1 ? "1/" + std::to_string(divisor) + " size (R)"
                             : status.preview_enabled ? std::string("full size")
                                                      : std::string("full size (R)");
  std::snprintf(text.data(), text.size(), "window %.1f ms a frame; moving: %s", status.window_ms,
                moving.c_str());
  return text.data();
}

PanelRequests draw_control_panel(Lesson& lesson, const ViewSchema& schema, Scene& scene,
                                 PanelState& state, const PanelStatus& status) {
  PanelRequests requests;
  const ImGuiIO& io = ImGui::GetIO();
  const float width = state.open ? kPanelWidth : kCollapsedPanelWidth;
  // A sidebar the height of the window: the scene renders beside it, never under it.
  ImGui::SetNextWindowPos(ImVec2(0.0F, 0.0F));
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y));
  constexpr ImGuiWindowFlags kSidebar = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoSavedSettings;
  ImGui::Begin("shadelab", nullptr, kSidebar);
  if (!state.open) {
    state.open = ImGui::Button(">", ImVec2(-1.0F, 0.0F));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the controls");
    ImGui::End();
    return requests;
  }
  ImGui::TextUnformatted(status.chapter.c_str());
  ImGui::SameLine(ImGui::GetContentRegionMax().x - ImGui::GetFrameHeight());
  if (ImGui::Button("<", ImVec2(ImGui::GetFrameHeight(), 0.0F))) state.open = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("hide the controls");
  ImGui::TextUnformatted(frame_time_line(status, scene.view.lights.size()).c_str());
  ImGui::TextUnformatted(window_time_line(status).c_str());
  if (!status.frame_note.empty()) ImGui::TextUnformatted(status.frame_note.c_str());
  if (!status.shader_error.empty()) {
    // A broken edit keeps the last good program on screen; say so, with the compiler's words.
    ImGui::TextColored(ImVec4(1.0F, 0.4F, 0.4F, 1.0F), "Shader error (showing last good):");
    ImGui::TextWrapped("%s", status.shader_error.c_str());
  }
  requests.reset_camera = ImGui::Button("Reset camera");
  ImGui::SameLine();
  requests.screenshot = ImGui::Button("Screenshot (S)");
  ImGui::SameLine();
  requests.save_view = ImGui::Button("Save view");
  options_section(schema.options, scene.view);
  objects_section(scene);
  lights_section(scene.view);
  lesson.panel(scene);
  if (status.extra) status.extra();
  ImGui::Separator();
  ImGui::TextDisabled("%s", status.backend.c_str());
  ImGui::End();
  return requests;
}

int panel_pixels(const PanelState& state) {
  const float width = state.open ? kPanelWidth : kCollapsedPanelWidth;
  return static_cast<int>(width * ImGui::GetIO().DisplayFramebufferScale.x + 0.5F);
}

}  // namespace shadelab
