package ua.lab4.gles.desktop.preview

import org.lwjgl.glfw.GLFW.GLFW_KEY_5
import org.lwjgl.glfw.GLFW.GLFW_KEY_9
import org.lwjgl.glfw.GLFW.GLFW_KEY_A
import org.lwjgl.glfw.GLFW.GLFW_KEY_BACKSPACE
import org.lwjgl.glfw.GLFW.GLFW_KEY_C
import org.lwjgl.glfw.GLFW.GLFW_KEY_D
import org.lwjgl.glfw.GLFW.GLFW_KEY_E
import org.lwjgl.glfw.GLFW.GLFW_KEY_F
import org.lwjgl.glfw.GLFW.GLFW_KEY_G
import org.lwjgl.glfw.GLFW.GLFW_KEY_H
import org.lwjgl.glfw.GLFW.GLFW_KEY_K
import org.lwjgl.glfw.GLFW.GLFW_KEY_L
import org.lwjgl.glfw.GLFW.GLFW_KEY_P
import org.lwjgl.glfw.GLFW.GLFW_KEY_Q
import org.lwjgl.glfw.GLFW.GLFW_KEY_R
import org.lwjgl.glfw.GLFW.GLFW_KEY_S
import org.lwjgl.glfw.GLFW.GLFW_KEY_T
import org.lwjgl.glfw.GLFW.GLFW_KEY_V
import org.lwjgl.glfw.GLFW.GLFW_KEY_W
import org.lwjgl.glfw.GLFW.GLFW_KEY_X
import org.lwjgl.glfw.GLFW.GLFW_KEY_Y
import org.lwjgl.glfw.GLFW.GLFW_KEY_Z
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.lighting.ColorSwatch
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.scene.LightingLab

/**
 * The preview's workbench keys (GLFW key codes), applied to the current scene of a [LightingLab]:
 * 5-9 the presets (diffuse only, diffuse + ambient, all three, the mode's own = reset, cyan light on yellow);
 * Q/A Ka up/down, W/S Kd, E/D Ks (0.05 steps), R/F p (×/÷ 1.25), T/G kq (0.05), Y/H I (0.1);
 * Z, X, C, V switch ambient, diffuse, specular, F(D); L and K cycle the light's and the surface's colour;
 * each [ModelOption]'s key ([ModelOption.previewKey]) flips it to its next value;
 * P the probe switch (a click or drag then probes), Backspace clears the probe; + and − add and remove lights
 * ([LightKeys], which also has L and Y/H while a light past light 1 is selected). Values stop at their ranges; a
 * coefficient's key switches its term on by the engine's rule ([Coefficient.set]), as the app's sliders do.
 */
object WorkbenchKeys {
    /** The keys, for the window title and `--help`: each option's part is its [ModelOption.previewSummary]. */
    val SUMMARY: String = "5-9 presets, Q/A W/S E/D Ka Kd Ks, R/F p, T/G kq, Y/H I, Z X C V terms, L/K colours, " +
        ModelOption.SHOWN.joinToString(", ") { it.previewSummary } + ", P probe, Backspace clear, " + LightKeys.SUMMARY

    /** Applies [key]; returns what changed (one line), or null when the key is not a workbench key. */
    fun apply(lab: LightingLab, key: Int): String? {
        LightKeys.apply(lab, key)?.let { return it }
        if (key in GLFW_KEY_5..GLFW_KEY_9) {
            val preset = LightingPreset.entries[key - GLFW_KEY_5]
            lab.applyPreset(preset)
            return "preset ${preset.cliName}"
        }
        return when (key) {
            GLFW_KEY_P -> {
                lab.probing = !lab.probing
                if (lab.probing) "probe on: click a surface" else "probe off: drags move the light again"
            }

            GLFW_KEY_BACKSPACE -> if (lab.clearProbe()) "probe cleared" else "no probe"

            else -> controlEdits[key]?.let { edit ->
                lab.setControls(edit(lab.scene.controls))
                "set"
            }
        }
    }

    /** The keys that edit the current scene's controls: the one table of them (declared before [keys]). */
    private val controlEdits: Map<Int, Edit> = mapOf<Int, Edit>(
        GLFW_KEY_Q to { c -> step(c, Coefficient.KA, K_STEP) },
        GLFW_KEY_A to { c -> step(c, Coefficient.KA, -K_STEP) },
        GLFW_KEY_W to { c -> step(c, Coefficient.KD, K_STEP) },
        GLFW_KEY_S to { c -> step(c, Coefficient.KD, -K_STEP) },
        GLFW_KEY_E to { c -> step(c, Coefficient.KS, K_STEP) },
        GLFW_KEY_D to { c -> step(c, Coefficient.KS, -K_STEP) },
        GLFW_KEY_R to { c -> Coefficient.SHININESS.let { it.set(c, it.clamp(c.shininess * P_FACTOR)) } },
        GLFW_KEY_F to { c -> Coefficient.SHININESS.let { it.set(c, it.clamp(c.shininess / P_FACTOR)) } },
        GLFW_KEY_T to { c -> step(c, Coefficient.KQ, K_STEP) },
        GLFW_KEY_G to { c -> step(c, Coefficient.KQ, -K_STEP) },
        GLFW_KEY_Y to { c -> step(c, Coefficient.INTENSITY, I_STEP) },
        GLFW_KEY_H to { c -> step(c, Coefficient.INTENSITY, -I_STEP) },
        GLFW_KEY_Z to { c -> c.copy(ambientOn = !c.ambientOn) },
        GLFW_KEY_X to { c -> c.copy(diffuseOn = !c.diffuseOn) },
        GLFW_KEY_C to { c -> c.copy(specularOn = !c.specularOn) },
        GLFW_KEY_V to { c -> c.copy(attenuationOn = !c.attenuationOn) },
        GLFW_KEY_L to { c -> c.copy(lightColor = next(ColorSwatch.of(c.lightColor)).rgb) },
        GLFW_KEY_K to { c -> c.copy(surfaceColor = nextOrOwn(ColorSwatch.of(c.surfaceColor), c.surfaceColor == null)) }
    ) + ModelOption.ALL.associate { o ->
        o.previewKey.code to { c: LightingControls -> c.with(o.next(c.options[o])) }
    }

    /** Every key [apply] answers (the presets, the probe's two, the controls' edits). */
    val keys: Set<Int> =
        (GLFW_KEY_5..GLFW_KEY_9).toSet() + GLFW_KEY_P + GLFW_KEY_BACKSPACE + controlEdits.keys + LightKeys.keys

    /** [c] with [k] moved [by] (rounded to 0.01, stopped at its range); the engine's rule switches its term on. */
    private fun step(c: LightingControls, k: Coefficient, by: Float) = k.set(c, stepped(k, k.of(c), by))

    /** [value] of [k] moved [by] a key press: rounded to 0.01, stopped at its range (also [LightKeys]' I). */
    internal fun stepped(k: Coefficient, value: Float, by: Float): Float =
        k.clamp(Math.round((value + by) * 100f) / 100f)

    /** The swatch after [s] (the first after none), round the list: the L and K keys' cycle. */
    internal fun next(s: ColorSwatch?): ColorSwatch =
        ColorSwatch.entries[((s?.ordinal ?: -1) + 1) % ColorSwatch.entries.size]

    /** Own colours, then each swatch, then own again. */
    private fun nextOrOwn(s: ColorSwatch?, own: Boolean) = when {
        own -> ColorSwatch.entries.first().rgb
        s == ColorSwatch.entries.last() -> null
        else -> next(s).rgb
    }

    private const val K_STEP = 0.05f
    internal const val I_STEP = 0.1f
    private const val P_FACTOR = 1.25f
}

/** An edit of the current scene's controls. */
private typealias Edit = (LightingControls) -> LightingControls
