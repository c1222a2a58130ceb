#include "reports/figure_palette.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reports/palette.h"

namespace vsss::reports {

PaletteKind parse_palette_kind(const std::string& name) {
  if (name == "default") return PaletteKind::Default;
  if (name == "greyscale" || name == "grayscale") return PaletteKind::Greyscale;
  if (name == "colourblind" || name == "colorblind") return PaletteKind::Colourblind;
  throw std::invalid_argument("unknown palette '" + name +
                              "' (known: default, greyscale, colourblind)");
}

FigurePalette FigurePalette::of(PaletteKind kind) {
  FigurePalette p;
  // The screen colours (palette.h, bt::status_fill_colour).
  p.field_surround = palette::kFieldSurround;
  p.field_floor = palette::kFieldFloor;
  p.field_line = palette::kFieldLine;
  p.legend_text = palette::kWhite;
  p.yellow = team_colour(TeamColor::Yellow);
  p.blue = team_colour(TeamColor::Blue);
  p.ball = palette::kBall;
  p.outline = palette::kBlack;
  p.triangulation = mix(palette::kPurple, palette::kFieldFloor, 0.6);
  p.success = {0x8f, 0xd1, 0x8f};
  p.failure = {0xf0, 0x8c, 0x8c};
  p.running = {0xf5, 0xd7, 0x6e};
  p.not_ticked = {0xee, 0xee, 0xee};
  p.node_text = palette::kText;
  p.edge = {90, 90, 90};
  p.goalkeeper = role_colour(Role::Goalkeeper);
  p.main = role_colour(Role::Main);
  p.assistant = role_colour(Role::Assistant);
  p.status_symbol = palette::kText;
  if (kind == PaletteKind::Default) return p;
  // Printed figures: a white floor with dark lines, so the page is not a black block.
  p.field_surround = {255, 255, 255};
  p.field_floor = {255, 255, 255};
  p.field_line = {110, 110, 110};
  p.legend_text = palette::kText;
  if (kind == PaletteKind::Colourblind) {
    // Okabe-Ito: told apart with protanopia, deuteranopia and tritanopia, and in grey.
    p.yellow = palette::kOrange;
    p.blue = palette::kBlue;
    p.ball = palette::kVermillion;
    p.triangulation = mix(palette::kPurple, p.field_floor, 0.4);
    p.success = palette::kGreen;
    p.failure = palette::kVermillion;
    p.running = palette::kYellow;
    p.not_ticked = {255, 255, 255};
    return p;
  }
  // Grey levels far enough apart (at least 40 of 255) to survive a printer; the statuses carry
  // symbols as well (tree_at_frame_figure.h).
  p.yellow = {215, 215, 215};
  p.blue = {95, 95, 95};
  p.ball = {0, 0, 0};
  p.outline = {0, 0, 0};
  p.triangulation = {200, 200, 200};
  p.success = {222, 222, 222};
  p.failure = {120, 120, 120};
  p.running = {180, 180, 180};
  p.not_ticked = {255, 255, 255};
  p.node_text = {0, 0, 0};
  p.edge = {60, 60, 60};
  p.goalkeeper = {40, 40, 40};
  p.main = {130, 130, 130};
  p.assistant = {210, 210, 210};
  p.status_symbol = {0, 0, 0};
  p.grey_ramp = true;
  return p;
}

Rgb FigurePalette::sequential(double t) const {
  if (!grey_ramp) return sequential_colour(t);
  return mix({200, 200, 200}, {0, 0, 0}, std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0));
}

Rgb FigurePalette::team(TeamColor t) const {
  switch (t) {
    case TeamColor::Yellow: return yellow;
    case TeamColor::Blue: return blue;
    case TeamColor::None: break;
  }
  return {200, 200, 200};
}

Rgb FigurePalette::status(bt::Status s) const {
  switch (s) {
    case bt::Status::Success: return success;
    case bt::Status::Failure: return failure;
    case bt::Status::Running: return running;
  }
  return not_ticked;
}

Rgb FigurePalette::role(Role r) const {
  switch (r) {
    case Role::Goalkeeper: return goalkeeper;
    case Role::Main: return main;
    case Role::Assistant: return assistant;
  }
  return {120, 120, 120};
}

Rgb FigurePalette::tree(TeamColor t) const {
  // On the dark floor a dimmed team colour recedes; on paper the same dimming fades to nothing.
  return mix(team(t), field_floor, field_floor == Rgb{255, 255, 255} ? 0.3 : 0.55);
}

double grey_level(Rgb c) {
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}

}  // namespace vsss::reports
