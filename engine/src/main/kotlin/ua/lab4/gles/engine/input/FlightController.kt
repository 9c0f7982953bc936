package ua.lab4.gles.engine.input

import ua.lab4.gles.engine.camera.FlightCamera

/**
 * Flies a [FlightCamera] with touch (mode Nine Cubes). Speeds are per full screen, so the same swipe does the same
 * on every screen:
 * - one finger, horizontal: turn right/left, [yawPerScreenWidth] degrees per screen width (drag right = turn right);
 * - one finger, vertical: fly forward/back along the view direction, [distancePerScreenHeight] units per screen
 *   height (drag up = forward);
 * - adjust (two fingers, or one pointer that started in the [EdgeStrip]: see [GestureRouter]), vertical: pitch,
 *   [pitchPerScreenHeight] degrees per screen height (drag up = nose up); forward then flies along the new direction.
 * Adding or lifting a finger never moves the camera. GL thread only.
 */
public class FlightController(
    public val camera: FlightCamera,
    private val yawPerScreenWidth: Float = 120f,
    private val distancePerScreenHeight: Float = 10f,
    private val pitchPerScreenHeight: Float = 90f
) {
    private val tracker = DragTracker()

    /** One touch [sample]: it drags or, when it [TouchInput.adjusts], pitches; returns true when the camera moved. */
    internal fun touch(sample: TouchInput): Boolean {
        if (tracker.update(sample.x, sample.y, sample.pointerCount) != DragTracker.Step.MOVED) return false
        val w = sample.width.coerceAtLeast(1).toFloat()
        val h = sample.height.coerceAtLeast(1).toFloat()
        val dx = tracker.dx
        val dy = tracker.dy
        if (!sample.adjusts) {
            camera.turn(dx / w * yawPerScreenWidth)
            camera.move(-dy / h * distancePerScreenHeight)
            return dx != 0f || dy != 0f
        }
        val pitch = camera.pitch
        camera.tilt(-dy / h * pitchPerScreenHeight)
        return camera.pitch != pitch // an adjust drag only pitches: sideways, or at the limit, nothing moves
    }

    /** Ends the current gesture (mode switch): the next touch starts afresh and moves nothing. */
    public fun endGesture(): Unit = tracker.end()
}
