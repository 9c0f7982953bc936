package ua.lab4.gles.app.screen

import ua.lab4.gles.R
import ua.lab4.gles.engine.scene.LightPlacement
import ua.lab4.gles.engine.scene.Mode

/**
 * The menu item and title of one [Mode] (strings in values/ and values-uk/): [of] is the app's one per-mode table,
 * an exhaustive `when` (a new mode does not compile until it has its row here). What a drag does and what the height
 * control changes are the scene's own ([gestureHint], [AdjustUi]), not the mode's.
 */
class ModeUi private constructor(val mode: Mode, val menuId: Int, val title: Int) {
    companion object {
        fun of(mode: Mode): ModeUi = when (mode) {
            Mode.DIFFUSE -> ModeUi(mode, R.id.mode_diffuse, R.string.mode_diffuse)
            Mode.SPECULAR -> ModeUi(mode, R.id.mode_specular, R.string.mode_specular)
            Mode.PYRAMID -> ModeUi(mode, R.id.mode_pyramid, R.string.mode_pyramid)
            Mode.NINE_CUBES -> ModeUi(mode, R.id.mode_nine_cubes, R.string.mode_nine_cubes)
        }

        /** One per mode, in [Mode] (menu) order. */
        val entries: List<ModeUi> = Mode.entries.map(::of)

        fun ofMenuId(id: Int): ModeUi? = entries.firstOrNull { it.menuId == id }

        /** The hint's gesture line where the scene's light is [light]: a drag moves it, or flies its camera. */
        fun gestureHint(light: LightPlacement): Int = when (light) {
            LightPlacement.DRAGGED -> R.string.hint_light
            LightPlacement.AT_CAMERA -> R.string.hint_nine_cubes
        }
    }
}
