package ua.lab4.gles.app.screen

import ua.lab4.gles.R
import ua.lab4.gles.engine.scene.Mode

/** The menu item, title, gesture hint and height-control label of each [Mode] (strings in values/ and values-uk/). */
enum class ModeUi(val mode: Mode, val menuId: Int, val title: Int, val hint: Int, val heightLabel: Int) {
    DIFFUSE(Mode.DIFFUSE, R.id.mode_diffuse, R.string.mode_diffuse, R.string.hint_light, R.string.height_label),
    SPECULAR(Mode.SPECULAR, R.id.mode_specular, R.string.mode_specular, R.string.hint_light, R.string.height_label),
    PYRAMID(Mode.PYRAMID, R.id.mode_pyramid, R.string.mode_pyramid, R.string.hint_light, R.string.height_label),
    NINE_CUBES(
        Mode.NINE_CUBES,
        R.id.mode_nine_cubes,
        R.string.mode_nine_cubes,
        R.string.hint_nine_cubes,
        R.string.pitch_label
    )
    ;

    companion object {
        fun of(mode: Mode): ModeUi = entries.first { it.mode == mode }

        fun ofMenuId(id: Int): ModeUi? = entries.firstOrNull { it.menuId == id }
    }
}
