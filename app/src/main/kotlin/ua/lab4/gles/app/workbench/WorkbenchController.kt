package ua.lab4.gles.app.workbench

import android.content.Context
import java.util.EnumMap
import org.joml.Vector3fc
import ua.lab4.gles.app.gl.LabCommands
import ua.lab4.gles.app.gl.LightsState
import ua.lab4.gles.app.gl.ProbeReadout
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.SceneTraits

/**
 * The UI side of the lab: the ONLY UI copy of the mode shown, the probe switch, each mode's [LightingControls] and
 * [LightsState] (read from the restored [lab] before the GL thread first uses it; the lights then follow the GL
 * view's reports, [onLightsChanged]), the [panel] that shows them, and the probe's numbers ([probe], read from
 * [readout] when [onProbeChanged] is called). Every change goes to the engine through [commands] (the GL view, which
 * carries it to the GL thread); [onChanged] then tells the screen to redraw the hint. UI thread only.
 */
class WorkbenchController(
    context: Context,
    lab: LightingLab,
    private val commands: LabCommands,
    private val readout: ProbeReadout,
    private val onChanged: () -> Unit
) : WorkbenchPanel.Listener {
    private val controls = EnumMap<Mode, LightingControls>(Mode::class.java).apply {
        for ((mode, scene) in lab.scenes) put(mode, scene.controls)
    }
    private val defaults = lab.scenes.mapValues { it.value.defaultControls }
    private val lights = EnumMap<Mode, LightsState>(Mode::class.java).apply {
        for ((mode, scene) in lab.scenes) put(mode, LightsState.of(scene))
    }

    /** What each mode's scene allows ([SceneTraits]: its light, lights, what the height control changes), read once. */
    val traits: Map<Mode, SceneTraits> = lab.scenes.mapValues { it.value.traits }

    /** The mode shown. */
    var mode: Mode = lab.mode
        private set

    /** The probe switch. */
    var probing: Boolean = lab.probing
        private set

    /** The current mode's controls. */
    val currentControls: LightingControls get() = controls.getValue(mode)

    /** The current mode's lights, as the GL view last reported them (and the colours asked of it since). */
    val currentLights: LightsState get() = lights.getValue(mode)

    /** The probe's numbers as last read, every light's; valid while [probeShown]. */
    val probe = ProbeReading()

    /** Whether the last frame showed a probe. */
    var probeShown = false
        private set

    val panel = WorkbenchPanel(context, this)

    init {
        panel.show(currentControls, probing, currentLights)
    }

    /** Switches to [newMode]: the engine shows it, the panel shows its controls. */
    fun showMode(newMode: Mode) {
        mode = newMode
        commands.showMode(newMode)
        panel.show(currentControls, probing, currentLights)
        onChanged()
    }

    /** The GL view says the probe's numbers changed: read them. */
    fun onProbeChanged() {
        probeShown = readout.read(probe)
        onChanged()
    }

    override fun onControls(controls: LightingControls) {
        this.controls[mode] = controls
        commands.setControls(controls)
        onChanged()
    }

    override fun onPreset(preset: LightingPreset) {
        val next = preset.applyTo(currentControls, defaults.getValue(mode))
        panel.show(next, probing, currentLights)
        onControls(next)
    }

    override fun onProbing(on: Boolean) {
        probing = on
        panel.show(currentControls, on, currentLights)
        commands.setProbing(on)
        onChanged()
    }

    override fun onClearProbe() = commands.clearProbe()

    override fun onAddLight() = commands.addLight()

    override fun onRemoveLight() = commands.removeLight()

    override fun onNextLight() {
        val now = currentLights
        if (now.count > 1) commands.selectLight((now.selected + 1) % now.count)
    }

    override fun onLightColor(index: Int, hue: Vector3fc, intensity: Float) {
        lights[mode] = currentLights.withLight(index, hue, intensity)
        commands.setLightColor(index, hue, intensity)
    }

    /** The GL view says [mode]'s lights are now [state] (one added or removed, another selected by a press). */
    fun onLightsChanged(mode: Mode, state: LightsState) {
        if (lights[mode] == state) return
        lights[mode] = state
        if (mode != this.mode) return
        panel.show(currentControls, probing, state)
        onChanged()
    }
}
