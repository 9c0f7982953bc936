package ua.lab4.gles.desktop.bench

import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.scene.LightingLab

/**
 * A workbench switch `./lab4 bench` times the first frame after: [prepare] sets up what the switch needs (the probe
 * for the probe's switch; false: the switch does not apply to the mode), [flip] is the switch itself, through the
 * lab's own operations as the app's panel does it (false: it changed nothing; a model switch whose term is off,
 * e.g. Blinn-Phong without a highlight, changes the controls but not the program). [entries]: a light added, each
 * [ModelOption] switched to its second value, the probe off.
 */
internal abstract class BenchSwitch(val label: String) {
    open fun prepare(lab: LightingLab): Boolean = true

    abstract fun flip(lab: LightingLab): Boolean

    override fun toString(): String = label

    /** [option] switched to its second value, with what it declares it needs to show ([ModelOption.benchControls]). */
    private class Option(private val option: ModelOption<*>) : BenchSwitch(option.benchLabel) {
        override fun flip(lab: LightingLab): Boolean =
            lab.setControls(option.benchControls(lab.scene.controls.with(option.values[1])))
    }

    companion object {
        private val LIGHT_ADDED = object : BenchSwitch("light added") {
            override fun flip(lab: LightingLab) = lab.addLight()
        }

        private val PROBE_OFF = object : BenchSwitch("probe off") {
            override fun prepare(lab: LightingLab) = FrameAllocation.probeNearCentre(lab)

            override fun flip(lab: LightingLab) = lab.clearProbe()
        }

        /** Every switch, in the bench's order. */
        val entries: List<BenchSwitch> = listOf(LIGHT_ADDED) + ModelOption.ALL.map(::Option) + PROBE_OFF
    }
}
