package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.joml.Vector3fc
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingVariant

/**
 * The colours of the lights added past light 1 (index 1..3; light 1's are the workbench's controls): each its hue
 * (channels 0-1) and intensity I, ranged as the workbench's, and C = hue × I, kept current. Each new light starts
 * with its own hue from [DEFAULT_HUES] (orange, sky blue, green: told apart at a glance) and light 1's intensity.
 */
internal class ExtraLights {
    private val hues = Array(LightingVariant.MAX_LIGHTS) { Vector3f(DEFAULT_HUES[it]) }
    private val intensities = FloatArray(LightingVariant.MAX_LIGHTS) { 1f }
    private val colors = Array(LightingVariant.MAX_LIGHTS) { Vector3f(DEFAULT_HUES[it]) }

    fun hue(j: Int): Vector3fc = hues[j]

    fun intensity(j: Int): Float = intensities[j]

    /** C_j = hue × I. */
    fun color(j: Int): Vector3fc = colors[j]

    /** Light [j] as new: its default hue, intensity [i]. */
    fun reset(j: Int, i: Float) {
        set(j, DEFAULT_HUES[j], i)
    }

    /** Light [j] gets [hue] and [i]; an out-of-range value is an IllegalArgumentException naming it. */
    fun set(j: Int, hue: Vector3fc, i: Float): Boolean {
        require(LightingControls.isColor(hue)) { "light ${j + 1}'s colour channels must be 0-1 (got $hue)" }
        require(Coefficient.INTENSITY.accepts(i)) {
            "light ${j + 1}'s intensity must be ${Coefficient.INTENSITY.range} (got $i)"
        }
        if (hues[j] == hue && intensities[j] == i) return false
        hues[j].set(hue)
        intensities[j] = i
        colors[j].set(hue).mul(i)
        return true
    }

    /** Light [j] at [position] into [state] from [at]: x, y, z, the hue's r, g, b, I. */
    fun write(j: Int, position: Vector3fc, state: FloatArray, at: Int) {
        floatArrayOf(position.x(), position.y(), position.z(), hues[j].x, hues[j].y, hues[j].z, intensities[j])
            .copyInto(state, at)
    }

    /** Whether [count] lights written by [write] from [from] on have hues and intensities in range. */
    fun readable(state: FloatArray, from: Int, count: Int): Boolean = (0 until count).all { k ->
        val at = from + k * FLOATS
        (3..5).all { LightingControls.isChannel(state[at + it]) } && Coefficient.INTENSITY.accepts(state[at + 6])
    }

    /** Light [j]'s hue and intensity from what [write] put at [at] (checked by [readable]). */
    fun read(j: Int, state: FloatArray, at: Int) {
        set(j, Vector3f(state[at + 3], state[at + 4], state[at + 5]), state[at + 6])
    }

    companion object {
        /** Floats per added light in the saved state. */
        const val FLOATS = 7

        /** Light j's starting hue (index 0, light 1, is white: it has the workbench's own). */
        val DEFAULT_HUES: List<Vector3fc> = listOf(
            Vector3f(1f),
            Vector3f(1f, 0.6f, 0.25f),
            Vector3f(0.35f, 0.65f, 1f),
            Vector3f(0.45f, 1f, 0.45f)
        )
    }
}
