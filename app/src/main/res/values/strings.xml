<?xml version="1.0" encoding="utf-8"?>
<resources>
    <string name="app_name" translatable="false">Lab4_GLES</string>
    <!-- The assignment names the four menu items literally, and a teacher checks them against it: the same in
         every language (so not translated; the menu's other items and every hint are). -->
    <string name="mode_diffuse" translatable="false">Diffuse lighting</string>
    <string name="mode_specular" translatable="false">Specular lighting</string>
    <string name="mode_pyramid" translatable="false">Pyramid</string>
    <string name="mode_nine_cubes" translatable="false">Nine Cubes</string>
    <string name="hint_light">Drag: move the light. Drag up/down on the height control at the right (or with two fingers): raise or lower it.</string>
    <string name="hint_nine_cubes">Drag left/right: turn. Drag up/down: fly forward/back. Drag up/down on the pitch control at the right (or with two fingers): pitch.</string>
    <string name="height_label">height</string>
    <string name="pitch_label">pitch</string>
    <string name="no_gles3">This device does not support OpenGL ES 3, which Lab4_GLES needs to draw its scenes.</string>
    <string name="render_failed_shaders">The shaders could not be built on this device:\n%1$s</string>
    <string name="render_failed_gl">An OpenGL ES call failed while drawing:\n%1$s</string>
    <string name="no_surface_format">No RGBA8888, RGBX8888 or RGB565 surface with a depth buffer here; drawing with the deepest there is (%1$s).</string>
    <string name="slider_value" translatable="false">%1$s %2$s</string>
    <string name="menu_workbench">Workbench</string>
    <string name="menu_probe">Probe</string>
    <string name="probe_switch">Probe</string>
    <string name="probe_clear">Clear probe</string>
    <string name="reset">Reset</string>
    <string name="preset_diffuse_only">Diffuse only</string>
    <string name="preset_diffuse_ambient">Diffuse + ambient</string>
    <string name="preset_all_three">All three</string>
    <string name="preset_mode">Assignment set</string>
    <string name="preset_cyan_on_yellow">Cyan light, yellow surface</string>
    <string name="term_ambient">Ambient</string>
    <string name="term_diffuse">Diffuse</string>
    <string name="term_specular">Specular</string>
    <string name="term_attenuation">F(D)</string>
    <string name="label_light_color">Light</string>
    <string name="label_surface_color">Surface</string>
    <string name="swatch_own">own</string>
    <string name="swatch_white">white</string>
    <string name="swatch_cyan">cyan</string>
    <string name="swatch_yellow">yellow</string>
    <string name="swatch_red">red</string>
    <string name="swatch_green">green</string>
    <string name="swatch_blue">blue</string>
    <string name="hint_probing">Probe on: touch a surface to probe it, drag to move along it. Switch it off to move the light again.</string>
    <string name="probe_reading">Probe: θ %1$s°, α %2$s°, cosθ %3$s, cosᵖα %4$s, D %5$s, F(D) %6$s\nambient %7$s + diffuse %8$s + specular %9$s = %10$s</string>
    <string name="probe_legend">Arrows: N white, L yellow (to the light, one per light), R pink (mirrored; with Blinn-Phong H violet, halfway between L and V, instead), V cyan (to the eye, seen end-on)</string>
    <string name="height_value">height %1$s</string>
    <string name="pitch_value">pitch %1$s°</string>
    <string name="spoken_ka">ambient coefficient</string>
    <string name="spoken_kd">diffuse coefficient</string>
    <string name="spoken_ks">specular coefficient</string>
    <string name="spoken_shininess">shininess</string>
    <string name="spoken_kq">attenuation coefficient</string>
    <string name="spoken_intensity">intensity</string>
    <string name="swatch_description" translatable="false">%1$s: %2$s</string>
    <string name="menu_report_shot">Shot for the report</string>
    <string name="menu_report_shot_description">Shot for the report: save the screen and its parameters to Documents/Lab4_GLES</string>
    <string name="shot_saved">Saved to %1$s: %2$s.png and %2$s.json</string>
    <string name="shot_failed">Shot not saved: %1$s</string>
    <string name="shot_needs_storage">Shot not saved: on Android 9 it needs permission to write to the phone storage.</string>
    <!-- The lighting options' strings: names the engine's ModelOption declares, each a row of OptionStrings' table
    (OptionStringsTest keeps the table and the declared names equal). -->
    <string name="model_ambient_inside">Ambient inside F(D)</string>
    <string name="model_ambient_forced">Ambient outside F(D): several lights</string>
    <string name="model_phong">Phong (R)</string>
    <string name="model_blinn">Blinn-Phong (H)</string>
    <string name="model_per_fragment">Per fragment</string>
    <string name="model_per_vertex">Per vertex</string>
    <string name="hint_ambient_outside">Ambient outside F(D): Ia·Ka is not dimmed with distance, only the light’s own terms are (the assignment’s first formula).</string>
    <string name="hint_ambient_forced">Several lights: the ambient term stands outside F(D), as in the assignment’s formula for several sources.</string>
    <string name="hint_blinn">Blinn-Phong: cosᵖ of the angle between N and H = normalize(L + V) instead of R and V; at the same p the highlight is wider.</string>
    <string name="hint_per_vertex">Per vertex (Gouraud): the colour is computed at the vertices and interpolated; a small highlight between vertices vanishes.</string>
    <string name="light_add">Add light</string>
    <string name="light_remove">Remove light %1$d</string>
    <string name="light_remove_none">Remove light</string>
    <string name="lights_one">One light</string>
    <string name="lights_selected">Light %1$d of %2$d (touched last)</string>
    <string name="lights_camera">One light, the camera’s: it moves with you</string>
    <string name="lights_why_camera">the one light here is the camera’s</string>
    <string name="lights_why_full">the most there can be is %1$d</string>
    <string name="lights_why_first">light 1 always stays</string>
    <string name="light_next">Next light</string>
    <string name="lights_why_one">there is one light</string>
    <string name="lights_disabled" translatable="false">%1$s: %2$s</string>
    <string name="label_light_n">Light %1$d</string>
    <string name="spoken_intensity_n">intensity of light %1$d</string>
    <string name="height_of_light">light %1$d: %2$s</string>
    <string name="probe_reading_head">Probe (N and V the same for every light): ambient %1$s</string>
    <string name="probe_reading_light">L%1$d, R%1$d: θ %2$s°, α %3$s°, cosθ %4$s, cosᵖα %5$s, D %6$s, F(D) %7$s; diffuse %8$s + specular %9$s</string>
    <string name="probe_reading_sum">Sum over the lights: C = %1$s</string>
    <string name="menu_check_device">Check this device</string>
    <string name="check_title">Device check</string>
    <string name="check_started">Checking…</string>
    <string name="check_stopped">Check stopped: %1$s. Nothing saved.</string>
    <string name="check_reason_paused">app left</string>
    <string name="check_reason_context">GL context lost</string>
    <string name="check_verdict_pass">PASS: pixels match the formula</string>
    <string name="check_verdict_fail">FAIL: pixels differ from the formula</string>
    <string name="check_verdict_error">ERROR: check not finished</string>
    <string name="check_not_saved">Check not saved: %1$s</string>
</resources>
