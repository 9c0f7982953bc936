package ua.lab4.gles.app.screen

import android.content.Context
import android.widget.TextView
import ua.lab4.gles.R
import ua.lab4.gles.app.gl.ConfigSizes
import ua.lab4.gles.app.gl.SurfaceFormat
import ua.lab4.gles.app.workbench.OptionStrings
import ua.lab4.gles.app.workbench.WorkbenchController
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.Mode

/**
 * Keeps the [hint] and the [heightControl]'s spoken value current: holds what the GL view reported (a failure, an odd
 * surface) and, on [refresh], hands that with the [workbench]'s state and the [stage]'s shape to [HintText].
 * UI thread only.
 */
class HintPresenter(
    private val context: Context,
    private val hint: TextView,
    private val stage: StageLayout,
    private val heightControl: HeightControl,
    private val workbench: WorkbenchController
) {
    private val words = HintWords(
        gestures = workbench.traits.mapValues { context.getString(ModeUi.gestureHint(it.value.light)) },
        probing = context.getString(R.string.hint_probing),
        probeReading = context.getString(R.string.probe_reading),
        probeLights = ProbeWords(
            head = context.getString(R.string.probe_reading_head),
            light = context.getString(R.string.probe_reading_light),
            sum = context.getString(R.string.probe_reading_sum)
        ),
        shadersFailed = context.getString(R.string.render_failed_shaders),
        glCallFailed = context.getString(R.string.render_failed_gl),
        oddSurface = context.getString(R.string.no_surface_format),
        model = ModelWords(
            OptionStrings(context).let { names -> ModelOption.ALL.flatMap { it.hintNames }.associateWith(names::text) }
        )
    )

    /** Why nothing can be drawn, or null; while set it stays on screen in every mode. */
    var failure: RenderFailure? = null
        set(value) {
            field = value
            refresh()
        }

    /** The EGL configs there were when none had an accepted format, or null. */
    var oddSurface: List<ConfigSizes>? = null
        set(value) {
            field = value
            refresh()
        }

    /** Shows the hint for the state now. */
    fun refresh() {
        val bench = workbench
        hint.text = HintText.of(
            HintState(
                bench.mode,
                failure,
                // the config EglConfigChooser draws with: the one SurfaceFormat.fallback picks
                oddSurface?.let { sizes -> sizes.getOrNull(SurfaceFormat.fallback(sizes))?.toString() ?: "-" },
                bench.currentControls,
                bench.probing,
                bench.probeShown,
                bench.probe,
                stage.landscape,
                stage.panelOpen,
                bench.currentLights.count
            ),
            words
        )
    }

    /** The mode's label on the height control. */
    fun showMode(mode: Mode) {
        heightControl.label = context.getString(adjustUi(mode).label)
    }

    /**
     * After a change in [mode]: the selected light's height (world units) or the camera's pitch (degrees), for
     * TalkBack; with several lights it names the light ("light 2: height 0.93").
     */
    fun showHeight(mode: Mode, value: Float) {
        if (mode != workbench.mode) return
        val spoken = adjustUi(mode).spoken(context, value)
        val lights = workbench.currentLights
        heightControl.showValue(
            if (lights.count > 1) context.getString(R.string.height_of_light, lights.selected + 1, spoken) else spoken
        )
    }

    private fun adjustUi(mode: Mode) = AdjustUi.of(workbench.traits.getValue(mode).adjusts)
}
