package ua.lab4.gles.app.workbench

import android.content.Context
import ua.lab4.gles.R
import ua.lab4.gles.engine.lighting.ColorSwatch
import ua.lab4.gles.engine.lighting.LightingPreset

/** The workbench's names for the engine's presets and colour swatches (exhaustive `when`s: a new one needs words). */
object PanelWords {
    /** Each [ColorSwatch]'s name in the user's language ("white", «білий»). */
    fun swatchNames(context: Context): Map<ColorSwatch, String> = ColorSwatch.entries.associateWith {
        context.getString(
            when (it) {
                ColorSwatch.WHITE -> R.string.swatch_white
                ColorSwatch.CYAN -> R.string.swatch_cyan
                ColorSwatch.YELLOW -> R.string.swatch_yellow
                ColorSwatch.RED -> R.string.swatch_red
                ColorSwatch.GREEN -> R.string.swatch_green
                ColorSwatch.BLUE -> R.string.swatch_blue
            }
        )
    }

    /** A preset button's label. */
    fun presetLabel(p: LightingPreset): Int = when (p) {
        LightingPreset.DIFFUSE_ONLY -> R.string.preset_diffuse_only
        LightingPreset.DIFFUSE_AMBIENT -> R.string.preset_diffuse_ambient
        LightingPreset.ALL_THREE -> R.string.preset_all_three
        LightingPreset.MODE_DEFAULT -> R.string.preset_mode
        LightingPreset.CYAN_ON_YELLOW -> R.string.preset_cyan_on_yellow
    }
}
