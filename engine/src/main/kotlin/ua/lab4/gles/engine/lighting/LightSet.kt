package ua.lab4.gles.engine.lighting

import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * The point lights the formula sums over, as the shader gets them: [count] lights (1..[LightingVariant.MAX_LIGHTS]),
 * light j at world [position] with C_j = colour × I ([color], may exceed 1), drawn as a point of [pointColor].
 * Light 0 is the assignment's one light. Preallocated and refreshed in place by its scene ([set]): reading it, as the
 * renderer and the probe do every frame, allocates nothing. GL thread only.
 */
public class LightSet {
    /** How many lights are on (the first [count] entries). */
    public var count: Int = 1
        private set

    private val positions = Array(LightingVariant.MAX_LIGHTS) { Vector3f() }
    private val colors = Array(LightingVariant.MAX_LIGHTS) { Vector3f(1f) }
    private val points = Array(LightingVariant.MAX_LIGHTS) { Vector3f(1f) }

    /** Light [j]'s world position. */
    public fun position(j: Int): Vector3fc = positions[j]

    /** Light [j]'s C = colour × intensity. */
    public fun color(j: Int): Vector3fc = colors[j]

    /** The colour light [j]'s point is drawn in ([pointColorOf] its [color]). */
    public fun pointColor(j: Int): Vector3fc = points[j]

    /** Sets how many lights are on, 1..MAX_LIGHTS (others are an [IllegalArgumentException]). */
    public fun resize(n: Int) {
        require(n in 1..LightingVariant.MAX_LIGHTS) { "1-${LightingVariant.MAX_LIGHTS} lights (got $n)" }
        count = n
    }

    /** Light [j] is at [position] with C = [color]. No allocation. */
    public fun set(j: Int, position: Vector3fc, color: Vector3fc) {
        positions[j].set(position)
        if (colors[j] != color) {
            colors[j].set(color)
            pointColorOf(color, points[j])
        }
    }

    /** Copies [other] into this set (a snapshot to keep while the scene's own set changes). */
    public fun set(other: LightSet): LightSet {
        resize(other.count)
        for (j in 0 until count) set(j, other.position(j), other.color(j))
        return this
    }

    public companion object {
        private const val MIN_CHANNEL = 1e-6f
        private const val OFF_GREY = 0.35f

        /**
         * The light of C = [c] at full brightness (its largest channel 1) into [into]: what its point is drawn in. A
         * light turned down to nothing (I = 0) is drawn dim grey, so its position stays visible.
         */
        public fun pointColorOf(c: Vector3fc, into: Vector3f): Vector3f {
            val brightest = maxOf(c.x(), c.y(), c.z())
            return if (brightest < MIN_CHANNEL) into.set(OFF_GREY) else into.set(c).div(brightest)
        }
    }
}
