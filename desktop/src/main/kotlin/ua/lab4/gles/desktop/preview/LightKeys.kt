package ua.lab4.gles.desktop.preview

import org.lwjgl.glfw.GLFW.GLFW_KEY_EQUAL
import org.lwjgl.glfw.GLFW.GLFW_KEY_H
import org.lwjgl.glfw.GLFW.GLFW_KEY_KP_ADD
import org.lwjgl.glfw.GLFW.GLFW_KEY_KP_SUBTRACT
import org.lwjgl.glfw.GLFW.GLFW_KEY_L
import org.lwjgl.glfw.GLFW.GLFW_KEY_MINUS
import org.lwjgl.glfw.GLFW.GLFW_KEY_Y
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.lighting.ColorSwatch
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.scene.LightingLab

/**
 * The preview's keys for several lights (GLFW key codes): + (= or the keypad's +) adds a light to the current scene
 * and selects it, − (- or the keypad's −) removes the light added last (light 1 stays), through [LightingLab]'s
 * operations. While a light past light 1 is selected (the one added or dragged last), L and Y/H change its colour
 * and intensity instead of light 1's (light 1's are the workbench's controls, [WorkbenchKeys]).
 */
object LightKeys {
    /** The keys, for the window title and `--help`. */
    const val SUMMARY = "+/− add/remove a light (L, Y/H: the selected light's colour, I)"

    /** The keys that add and remove lights. */
    val keys: Set<Int> = setOf(GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD, GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT)

    /** Applies [key]; returns what changed (one line), or null when the key is not for the lights. */
    fun apply(lab: LightingLab, key: Int): String? = when (key) {
        GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD -> add(lab)
        GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT -> remove(lab)
        GLFW_KEY_L, GLFW_KEY_Y, GLFW_KEY_H -> lab.scene.selectedLight.takeIf { it > 0 }?.let { edit(lab, it, key) }
        else -> null
    }

    /** "light 2 of 2 selected" and the like, or null with one light. */
    fun state(lab: LightingLab): String? {
        val s = lab.scene
        return if (s.lightCount == 1) null else "${s.lightCount} lights, light ${s.selectedLight + 1} selected"
    }

    private fun add(lab: LightingLab): String = when {
        lab.addLight() -> "light ${lab.scene.lightCount} added and selected: drag it, the height drag raises it"
        lab.scene.lightCount == LightingVariant.MAX_LIGHTS -> "${LightingVariant.MAX_LIGHTS} lights is the most"
        else -> "one light here, the camera's"
    }

    private fun remove(lab: LightingLab): String {
        val n = lab.scene.lightCount
        return if (lab.removeLight()) "light $n removed" else "light 1 stays"
    }

    /** L: light [j]'s next swatch; Y/H: its I up/down by 0.1, stopped at the ends of I's range (Coefficient). */
    private fun edit(lab: LightingLab, j: Int, key: Int): String {
        val s = lab.scene
        val hue = if (key == GLFW_KEY_L) {
            WorkbenchKeys.next(ColorSwatch.of(s.lightHue(j))).rgb
        } else {
            s.lightHue(j)
        }
        val by = when (key) {
            GLFW_KEY_Y -> WorkbenchKeys.I_STEP
            GLFW_KEY_H -> -WorkbenchKeys.I_STEP
            else -> 0f
        }
        val i = WorkbenchKeys.stepped(Coefficient.INTENSITY, s.lightIntensity(j), by)
        lab.setLightColor(j, hue, i)
        return "light ${j + 1}: colour (${hue.x()}, ${hue.y()}, ${hue.z()}), I $i"
    }
}
