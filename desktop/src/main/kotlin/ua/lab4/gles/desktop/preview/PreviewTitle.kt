package ua.lab4.gles.desktop.preview

import ua.lab4.gles.engine.lighting.FormulaText
import ua.lab4.gles.engine.scene.AdjustTarget
import ua.lab4.gles.engine.scene.LightingLab

/**
 * The preview window's title for the lab's state now: the mode, the probe, the lights (how many, which is selected,
 * when there are several), the formula, the gestures and keys.
 */
object PreviewTitle {
    fun of(lab: LightingLab): String {
        val probe = if (lab.probing) "PROBE ON (click a surface) — " else ""
        val formula = FormulaText.of(lab.scene.controls, lab.scene.lightCount).lineSequence().first()
        val lights = LightKeys.state(lab)?.let { "$it — " } ?: ""
        val adjusts = when (lab.scene.traits.adjusts) {
            AdjustTarget.LIGHT_HEIGHT -> "height"
            AdjustTarget.CAMERA_PITCH -> "pitch"
        }
        val gestures = ModeKeys.gestures(lab.scene.traits)
        return "Lab4_GLES — ${lab.mode.title} — $probe$lights$formula — $gestures; " +
            "drag in the right edge strip (or right-drag, wheel): $adjusts — keys 1-4: mode, " +
            "${WorkbenchKeys.SUMMARY}, Esc: quit"
    }
}
