package ua.lab4.gles.app.gl

import ua.lab4.gles.engine.scene.LightingLab

/**
 * Hands touch to the [lab] on the GL thread ([queue]: the view's queueEvent): a [TouchSample] per MotionEvent, the
 * height control's samples and wheel nudges at the view's right edge (the engine's edge strip adjusts there), and
 * a cancel. Asks for a frame when the lab changed and, when a gesture ends, tells the UI what it left ([reports]).
 * Called on the UI thread.
 */
class TouchFeed(
    private val lab: LightingLab,
    private val reports: LabReports,
    private val queue: (Runnable) -> Unit,
    private val requestRender: () -> Unit
) {
    /** One sample of the view's own touch. */
    fun send(sample: TouchSample) = queue {
        val changed = lab.touch(sample.x, sample.y, sample.pointerCount, newGesture = sample.starts)
        if (sample.pointerCount == 0) reports.publish()
        if (changed) requestRender()
    }

    /** One sample of the height control at [y], given at the right edge [x]: down or lifted, [starts] a gesture. */
    fun adjust(x: Float, y: Float, down: Boolean, starts: Boolean) =
        send(TouchSample(x, y, if (down) 1 else 0, starts))

    /** [steps] nudges (up is positive) as one short drag at the right edge [x] of a view [height] pixels high. */
    fun nudge(x: Float, height: Int, steps: Float) {
        if (!steps.isFinite() || steps == 0f) return
        val from = height / 2f
        val to = from - steps * height * NUDGE_SHARE
        queue {
            lab.touch(x, from, 1, newGesture = true)
            lab.touch(x, to, 1)
            lab.touch(x, to, 0)
            reports.publish()
        }
        requestRender()
    }

    /** The system took the gesture: it is undone. */
    fun cancel() {
        queue {
            lab.cancelGesture()
            reports.publish()
        }
        requestRender()
    }

    private companion object {
        /** One nudge step is this share of the view's height, dragged in the height control (a 20th). */
        const val NUDGE_SHARE = 0.05f
    }
}
