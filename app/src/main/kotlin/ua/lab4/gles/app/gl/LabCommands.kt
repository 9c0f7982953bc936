package ua.lab4.gles.app.gl

import org.joml.Vector3fc
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.scene.Mode

/**
 * What the UI asks of the engine. [LabSurfaceView] implements it by carrying each call to the GL thread
 * (GLSurfaceView.queueEvent), the one way the UI changes the engine. (The UI reads the lab only while the screen is
 * put together, before the GL thread starts; afterwards it learns of changes through GlEvents and ProbeReadout.)
 * Call on the UI thread only.
 */
interface LabCommands {
    /** Shows [mode] (ends any gesture). */
    fun showMode(mode: Mode)

    /** Sets the current mode's workbench [controls]. */
    fun setControls(controls: LightingControls)

    /** Turns the probe switch on or off. */
    fun setProbing(on: Boolean)

    /** Removes the current mode's probe. */
    fun clearProbe()

    /** Adds a light to the current mode (it becomes the selected one); nothing at its most or in Nine Cubes. */
    fun addLight()

    /** Removes the current mode's light added last (light 1 stays). */
    fun removeLight()

    /** Selects the current mode's light [index] without moving it (as a press on it does); no such light: nothing. */
    fun selectLight(index: Int)

    /**
     * Gives the current mode's light [index] (0 = light 1, whose colour and intensity are the controls') the [hue]
     * (channels 0-1) and [intensity]; an index the scene no longer has changes nothing.
     */
    fun setLightColor(index: Int, hue: Vector3fc, intensity: Float)

    /**
     * One sample of a height/pitch gesture from a control outside the scene: [y] in the GL view's pixels (origin
     * top-left), [down] false once the pointer is up, [starts] on the gesture's first sample.
     */
    fun adjust(y: Float, down: Boolean, starts: Boolean)

    /** Raises (positive) or lowers the light, or pitches the camera, by [steps] small steps (keys, wheel, TalkBack). */
    fun nudge(steps: Float)

    /** The system took the gesture (ACTION_CANCEL): the light, camera or probe goes back to where it started. */
    fun cancelGesture()
}
