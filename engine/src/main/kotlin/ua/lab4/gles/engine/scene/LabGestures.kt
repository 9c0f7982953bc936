package ua.lab4.gles.engine.scene

import ua.lab4.gles.engine.input.GestureRouter
import ua.lab4.gles.engine.input.TouchInput

/**
 * The [LightingLab]'s touch state: whether a gesture is open, whether it adjusts (the edge strip: [GestureRouter])
 * or drags, and the probe's picker. A fresh press ends whatever was thought to be going on, a cancel puts the scene
 * back where the gesture began, and [endAll] ends every scene's gesture (a mode switch, a light added, a restore).
 * Allocation-free; GL thread only.
 */
internal class LabGestures(private val scenes: Array<Scene>, private val view: LabView) {
    private val router = GestureRouter()
    private val input = TouchInput()
    private val picker = SurfacePicker()

    /** Whether a gesture began ([Scene.beginGesture]) and has not ended, been cancelled or cut. */
    private var open = false

    /** One touch sample for [scene] (see [LightingLab.touch]); with [probing], a one-pointer drag places the probe. */
    fun touch(scene: Scene, x: Float, y: Float, pointerCount: Int, newGesture: Boolean, probing: Boolean): Boolean {
        if (newGesture) endAll()
        if (pointerCount <= 0) {
            open = false
        } else if (!open) {
            scene.beginGesture()
            open = true
        }
        val width = view.width
        val height = view.height
        input.set(x, y, pointerCount, router.adjusts(x, y, pointerCount, width, height), width, height)
        if (probing && !input.adjusts && pointerCount >= 1) {
            // The scene's drag tracker does not see this sample: end its gesture so that the finger count it
            // knows cannot be stale when adjusting resumes (2 -> 1 -> 2 fingers would otherwise jump).
            scene.endGesture()
            return probeAt(scene, x, y)
        }
        return scene.touch(input, view.viewProjection)
    }

    /** Places [scene]'s probe on the surface under ([x], [y]); false, the probe unchanged, when nothing is there. */
    fun probeAt(scene: Scene, x: Float, y: Float): Boolean =
        picker.pick(scene, view.viewProjection, x, y, view.width, view.height)

    /** Undoes [scene]'s open gesture (refitting its start view) and ends every gesture; true when one was open. */
    fun cancel(scene: Scene): Boolean {
        val wasOpen = open
        if (wasOpen) {
            scene.cancelGesture()
            scene.frame(view.width, view.height, view.covered)
        }
        endAll()
        return wasOpen
    }

    /** Ends every scene's gesture; the next sample with a pointer down begins a new one. */
    fun endAll() {
        open = false
        router.reset()
        for (i in scenes.indices) scenes[i].endGesture()
    }
}
