package ua.lab4.gles.desktop.bench

import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate
import ua.lab4.gles.engine.scene.LightingLab

/**
 * A workbench switch `./lab4 bench` times the first frame after: [prepare] sets up what the switch needs (the probe
 * for [PROBE_OFF]; false: the switch does not apply to the mode), [flip] is the switch itself, through the lab's own
 * operations as the app's panel does it (false: it changed nothing; a model switch whose term is off, e.g.
 * Blinn-Phong without a highlight, changes the controls but not the program).
 */
internal enum class BenchSwitch(val label: String) {
    LIGHT_ADDED("light added") {
        override fun flip(lab: LightingLab) = lab.addLight()
    },
    BLINN_PHONG("Blinn-Phong") {
        override fun flip(lab: LightingLab) =
            lab.setControls(lab.scene.controls.copy(reflection = ReflectionModel.BLINN_PHONG))
    },
    PER_VERTEX("per vertex") {
        override fun flip(lab: LightingLab) =
            lab.setControls(lab.scene.controls.copy(shading = ShadingRate.PER_VERTEX))
    },
    AMBIENT_OUTSIDE("ambient outside F(D)") {
        override fun flip(lab: LightingLab) =
            lab.setControls(
                lab.scene.controls.copy(ambientPlacement = AmbientPlacement.OUTSIDE_F, attenuationOn = true)
            )
    },
    PROBE_OFF("probe off") {
        override fun prepare(lab: LightingLab) = FrameAllocation.probeNearCentre(lab)

        override fun flip(lab: LightingLab) = lab.clearProbe()
    };

    open fun prepare(lab: LightingLab): Boolean = true

    abstract fun flip(lab: LightingLab): Boolean
}
