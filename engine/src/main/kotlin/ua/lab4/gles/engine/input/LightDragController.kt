package ua.lab4.gles.engine.input

import org.joml.Matrix4fc
import org.joml.Vector3f

/**
 * Moves a point light with touch (modes Diffuse, Specular, Pyramid).
 *
 * - One finger: the light goes UNDER THE FINGER — the touch ray (through the inverse view-projection) is intersected
 *   with the horizontal plane at the light's height. A finger that remains after a two-finger gesture drags the
 *   light relatively from where it is, so lifting a finger never makes it jump.
 * - Adjust (two fingers, or one pointer that started in the [EdgeStrip]: see [GestureRouter]), vertical drag: the
 *   light's height changes by [heightPerScreen] units per full screen height (drag up = higher), so the same swipe
 *   does the same on every screen.
 * The light always stays inside [box]. Bad input (NaN, a ray parallel to the plane) leaves it where it is.
 * GL thread only.
 */
public class LightDragController(
    /** The light position, changed in place. */
    public val light: Vector3f,
    /** The box the light is kept inside. */
    public val box: LightBox,
    private val heightPerScreen: Float = DEFAULT_HEIGHT_PER_SCREEN
) {
    /** Whether [offset] is valid for the current one-finger drag. */
    private var anchored = false
    private val tracker = DragTracker()
    private val ray = ScreenRay()

    /** Where the touch ray meets the light's horizontal plane (scratch, per sample). */
    private val hit = Vector3f()

    /** The light minus the finger's hit point, kept for a relative drag (a finger left over from two). */
    private val offset = Vector3f()

    /** The light before this sample, to tell whether it moved. */
    private val before = Vector3f()

    init {
        box.clamp(light)
    }

    /**
     * One touch [sample] on a view seen through [viewProjection]: it drags or, when it [TouchInput.adjusts], changes
     * the height. Returns true when the light moved.
     */
    @Suppress("ReturnCount")
    internal fun touch(sample: TouchInput, viewProjection: Matrix4fc): Boolean {
        val step = tracker.update(sample.x, sample.y, sample.pointerCount)
        if (step == DragTracker.Step.IGNORED || step == DragTracker.Step.ENDED) return false
        before.set(light)
        if (!sample.adjusts) {
            if (step == DragTracker.Step.STARTED) {
                // A fresh touch puts the light under the finger; a finger left over from a two-finger gesture
                // drags it relatively from where it is, anchored at the first sample that hits the plane.
                anchored = tracker.previousPointers == 0
                offset.zero()
            }
            val onPlane = with(sample) { ray.hitHorizontalPlane(viewProjection, x, y, width, height, light.y, hit) }
            if (!onPlane) return false
            if (!anchored) {
                offset.set(light).sub(hit)
                anchored = true
                return false
            }
            light.set(hit.x + offset.x, light.y, hit.z + offset.z)
        } else if (step == DragTracker.Step.MOVED) {
            light.y -= tracker.dy / sample.height.coerceAtLeast(1) * heightPerScreen
        }
        box.clamp(light)
        return before != light
    }

    /** Ends the current gesture (mode switch): the next touch starts afresh, under the finger. */
    public fun endGesture() {
        tracker.end()
        anchored = false
    }

    /** Sets the light (restoring saved state); non-finite values are ignored, the rest clamped into the box. */
    public fun set(x: Float, y: Float, z: Float) {
        if (x.isFinite() && y.isFinite() && z.isFinite()) box.clamp(light.set(x, y, z))
    }

    public companion object {
        /** Units of height per full-screen vertical adjust drag (two fingers, or one in the edge strip). */
        public const val DEFAULT_HEIGHT_PER_SCREEN: Float = 3f
    }
}
