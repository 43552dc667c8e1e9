#include "io/gcode_macro.hpp"

#include <catch2/catch.hpp>

using namespace mlslice;

namespace {

const MacroValues kValues = {
    {"layer_height", "0.2"},
    {"max_layer_z", "12"},
    {"max_print_height", "210"},
    {"z_offset", "0"},
    {"temperature", "215,205"},
    {"printer_model", "MK3S"},
    {"print_settings_id", "0.20mm QUALITY @MK3"},
    {"filament_settings_id", "\"Prusament PLA\";\"Prusament PETG\""},
    {"filament_type", "PLA,FLEX"},
    {"has_wipe_tower", "0"},
    {"printer_notes", "Don't remove the following keywords!\nPRINTER_VENDOR_PRUSA3D\nPRINTER_MODEL_MK3\n"},
    {"notes", "first, second"},
};

}  // namespace

TEST_CASE("macros: placeholders in both spellings and with an index", "[gcode-macro]") {
  CHECK(expand_macros("M862.3 P \"[printer_model]\"", kValues) == "M862.3 P \"MK3S\"");
  CHECK(expand_macros("M104 S{temperature[1]} ; [temperature_0]", kValues) == "M104 S205 ; 215");
  CHECK(expand_macros("; [a comment in brackets]", kValues) == "; [a comment in brackets]");
  CHECK(expand_macros("{filament_settings_id[1]}", kValues) == "Prusament PETG");
}

TEST_CASE("macros: arithmetic, functions, strings and the ternary", "[gcode-macro]") {
  CHECK(expand_macros("G1 Z{z_offset+min(max_layer_z+1, max_print_height)}", kValues) == "G1 Z13");
  CHECK(expand_macros("{max(2, 3) * 1.5 - 1 / 4}", kValues) == "4.25");
  CHECK(expand_macros("{int(7.9)} {round(2.5)} {abs(-3)} {7 % 4}", kValues) == "7 3 3 3");
  CHECK(expand_macros("{\"\" + ((filament_type[1]==\"FLEX\") ? 1 : ((filament_type[1]==\"PVA\") ? 2 : 0))}", kValues) ==
        "1");
}

TEST_CASE("macros: if, elsif, else and endif, nested, with comparisons and regular expressions", "[gcode-macro]") {
  const std::string t =
      "{if layer_height<0.075}fine{elsif print_settings_id=~/.*(DETAIL|QUALITY) @MK3.*/}quality{else}draft{endif}";
  CHECK(expand_macros(t, kValues) == "quality");
  CHECK(expand_macros("{if not has_wipe_tower and max_layer_z < max_print_height}a{if 1 > 2}b{endif}c{endif}", kValues) ==
        "ac");
  CHECK(expand_macros("{if printer_model !~ /MK3.*/}x{else}y{endif}", kValues) == "y");
  // '.' matches a newline, as in PrusaSlicer's (Perl's) regular expressions: printer_notes
  // holds several lines.
  CHECK(expand_macros("{if printer_notes=~/.*PRINTER_MODEL_MK3.*/}mk3{endif}", kValues) == "mk3");
  // A text with a comma is one text without an index.
  CHECK(expand_macros("; {notes}", kValues) == "; first, second");
  // An inactive branch is not evaluated (its unknown keys are no error).
  CHECK(expand_macros("{if 0}{no_such_key}{endif}ok", kValues) == "ok");
}

TEST_CASE("macros: faults name the line and what is wrong", "[gcode-macro]") {
  CHECK_THROWS_WITH(expand_macros("G28\nM104 S{nozle_temp}", kValues),
                    "line 2 of the G-code template: '{nozle_temp}': unknown key 'nozle_temp'");
  CHECK_THROWS_WITH(expand_macros("{temperature[5]}", kValues),
                    "line 1 of the G-code template: '{temperature[5]}': temperature has 2 value(s), no [5]");
  CHECK_THROWS_WITH(expand_macros("{if 1}a", kValues), "the G-code template: an {if} has no {endif}");
  CHECK_THROWS_WITH(expand_macros("a\n\n{endif}", kValues), "line 3 of the G-code template: {endif} without {if}");
  CHECK_THROWS_WITH(expand_macros("{1 +}", kValues), "line 1 of the G-code template: '{1 +}': an operand is missing");
  CHECK_THROWS_WITH(expand_macros("M104 S{temperature", kValues), "line 1 of the G-code template: unclosed '{'");
  CHECK_THROWS_WITH(expand_macros("{foo(1, 2)}", kValues), "line 1 of the G-code template: '{foo(1, 2)}': unknown function foo");
}
