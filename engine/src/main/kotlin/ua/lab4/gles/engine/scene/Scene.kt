package ua.lab4.gles.engine.scene

import org.joml.Matrix4fc
import org.joml.Vector3f
import org.joml.Vector3fc
import ua.lab4.gles.engine.lighting.Lighting

/**
 * One mode's world: its objects, camera, light and lighting, whether it animates, and how touch changes it.
 * Pure state, no GL: the renderer uploads [objects] and draws them. GL thread only.
 */
sealed class Scene(val mode: Mode, val lighting: Lighting) {
    /** What to draw, in order. */
    abstract val objects: List<SceneObject>

    /** The viewer. */
    abstract val camera: Camera

    /** The point light's world position. */
    abstract val light: Vector3fc

    /** Whether the light is drawn as a bright point. */
    abstract val drawsLight: Boolean

    /** Whether the scene changes with time (needs continuous rendering). */
    open val animates: Boolean get() = false

    /** Brings time-dependent state to [timeSeconds] since the scene started. */
    open fun update(timeSeconds: Float) = Unit

    /**
     * One touch sample: centroid in pixels (origin top-left) of the [pointerCount] fingers down after the event.
     * Returns true when something visible changed.
     */
    @Suppress("LongParameterList")
    abstract fun touch(
        x: Float,
        y: Float,
        pointerCount: Int,
        width: Int,
        height: Int,
        viewProjection: Matrix4fc
    ): Boolean

    /** The state that touch changes, as floats (saved across rotation and process death). */
    abstract fun saveState(): FloatArray

    /** Restores [saveState]'s output; a wrong size or non-finite values are ignored. */
    abstract fun restoreState(state: FloatArray)

    companion object {
        /** The light point's colour: a bright warm white. */
        val LIGHT_POINT_COLOR: Vector3fc = Vector3f(1f, 1f, 0.55f)
    }
}
