package ua.lab4.gles.app.gl

import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.Mode

/** What the GL view tells the screen. [LabSurfaceView] calls every method on the UI thread (it posts them there). */
interface GlEvents {
    /** Why nothing can be drawn, or null once drawing works again. */
    fun onFailureChanged(failure: RenderFailure?)

    /** No EGL config had an accepted format: [sizes] are the ones there were (empty: no OpenGL ES 3 config at all). */
    fun onNoSurfaceFormat(sizes: List<ConfigSizes>)

    /** The vector probe's numbers changed (read them from [LabSurfaceView.probeReadout]); at most ~10 times a second. */
    fun onProbeChanged()

    /** After a change of [mode]'s lights (added, removed, another selected by a press, a colour): what they are now. */
    fun onLightsChanged(mode: Mode, lights: LightsState)

    /** After a height/pitch change in [mode]: the light's height (world units) or the camera's pitch (degrees). */
    fun onHeightChanged(mode: Mode, value: Float)
}
