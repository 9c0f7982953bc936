package ua.lab4.gles.app.screen

import android.app.Activity
import android.os.Build
import ua.lab4.gles.app.gl.ConfigSizes
import ua.lab4.gles.app.gl.GlEvents
import ua.lab4.gles.app.gl.GlStartup
import ua.lab4.gles.app.gl.LabSurfaceView
import ua.lab4.gles.app.gl.LightsState
import ua.lab4.gles.app.workbench.WorkbenchController
import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * The stage under the toolbar, put together once when the device has OpenGL ES 3, and kept in step: the [glView]
 * ([GlStartup] makes it, drawing [lab] with [clock]; its [GlEvents] come here), over it the [workbench] (the UI copy of
 * the mode, the probe switch and the controls, showing its panel), the [HeightControl] and the hint, placed by the
 * [layout] in the [screen]; [HintPresenter] keeps the hint current. It shows a mode, opens and closes the panel (on
 * Android 13+ with Back closing it first, [PanelBackCallback]) and hands each of the GL view's [GlEvents] to the part
 * it concerns. [onChanged] is called after each change the hint follows (the mode, the controls, the probe switch or
 * its numbers, the panel, the stage's shape), once the hint has. UI thread only.
 */
class StageController(
    activity: Activity,
    screen: ScreenLayout,
    lab: LightingLab,
    clock: AnimationClock,
    private val onChanged: () -> Unit
) : GlEvents {
    // The parts are built in this order; none calls ::refresh while being built (the hint presenter comes last),
    // and the GL view posts its events to the UI thread, so none arrives before the stage is complete.

    /** The GL view; its events come to this stage. */
    val glView: LabSurfaceView = GlStartup.createView(activity, lab, clock, events = this)

    /** The mode, the probe switch, each mode's controls, and the panel. */
    val workbench = WorkbenchController(activity, lab, glView, glView.probeReadout) { refresh() }

    private val heightControl = HeightControl(activity, glView)

    /** The GL view with the height control, the hint and the panel over it. */
    val layout = StageLayout(
        activity,
        glView,
        heightControl,
        screen.hint,
        workbench.panel,
        onCover = { right, bottom -> glView.cover(right, bottom) },
        onShape = { refresh() }
    )

    private val hints = HintPresenter(activity, screen.hint, layout, heightControl, workbench)

    /** Android 13+ only (made on first use, behind the version check). */
    private val back by lazy { PanelBackCallback(activity) { panelOpen = false } }

    init {
        screen.show(layout)
    }

    /** Whether the workbench panel is open. */
    var panelOpen: Boolean
        get() = layout.panelOpen
        set(open) {
            layout.panelOpen = open
            if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.TIRAMISU) back.follow(open)
            refresh()
        }

    /** Shows [mode]: the engine draws it, the panel shows its controls, the height control and the hint follow. */
    fun showMode(mode: Mode) {
        hints.showMode(mode)
        workbench.showMode(mode)
    }

    private fun refresh() {
        hints.refresh()
        onChanged()
    }

    override fun onFailureChanged(failure: RenderFailure?) {
        hints.failure = failure
    }

    override fun onNoSurfaceFormat(sizes: List<ConfigSizes>) {
        hints.oddSurface = sizes
    }

    override fun onProbeChanged() = workbench.onProbeChanged()

    override fun onLightsChanged(mode: Mode, lights: LightsState) = workbench.onLightsChanged(mode, lights)

    override fun onHeightChanged(mode: Mode, value: Float) = hints.showHeight(mode, value)
}
