package ua.lab4.gles.app.gl

import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * What the GL thread tells the UI after a change that is not drawn only (a gesture ended, a light added or removed,
 * a mode shown): the current scene's lights ([GlEvents.onLightsChanged], only when they differ from what was told
 * last for that mode) and then its height or pitch ([GlEvents.onHeightChanged]), each posted to the UI thread by
 * [post]. Lights first, so the UI knows which light a height belongs to. Once per change, never per frame (a
 * [LightsState] is a few small objects). [publish] on the GL thread only.
 */
class LabReports(private val lab: LightingLab, private val events: GlEvents, private val post: (Runnable) -> Unit) {
    /** What each mode's lights were when last told (GL thread). */
    private val told = HashMap<Mode, LightsState>()

    /** GL thread: tells the UI the current scene's lights (if they changed) and its height or pitch. */
    fun publish() {
        val mode = lab.mode
        val scene = lab.scene
        val lights = LightsState.of(scene)
        if (told[mode] != lights) {
            told[mode] = lights
            post { events.onLightsChanged(mode, lights) }
        }
        val value = scene.adjustedValue
        post { events.onHeightChanged(mode, value) }
    }
}
