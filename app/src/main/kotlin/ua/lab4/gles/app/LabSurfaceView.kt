package ua.lab4.gles.app

import android.annotation.SuppressLint
import android.content.Context
import android.opengl.GLSurfaceView
import android.view.MotionEvent
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.Mode

/**
 * The GL view: an OpenGL ES 3 context whose EGL config [EglConfigChooser] picks (RGBA8888 + depth, with fallbacks),
 * drawing [engine]. Thread contract: construct it and call its methods on the UI thread; every touch and mode change
 * reaches the engine on the GL thread through [queueEvent], and [latestSnapshot] is published back from there.
 * Renders continuously only while the current scene animates (Pyramid); otherwise on demand, after each input that
 * changed something. [onFailureChanged] and [onNoSurfaceFormat] are called on the GL thread.
 */
@SuppressLint("ViewConstructor")
class LabSurfaceView(
    context: Context,
    /** Owned by the GL thread once rendering starts. */
    val engine: LightingRenderer,
    clock: AnimationClock,
    /** Where the GL thread leaves the vector probe's numbers for the hint. */
    probeReadout: ProbeReadout?,
    onFailureChanged: (RenderFailure?) -> Unit,
    onNoSurfaceFormat: (List<ConfigSizes>) -> Unit
) : GLSurfaceView(context) {
    /** The engine state after the last change, for onSaveInstanceState (written on the GL thread). */
    @Volatile
    var latestSnapshot: LabSnapshot = engine.lab.snapshot()
        private set

    init {
        setEGLContextClientVersion(3)
        setEGLConfigChooser(EglConfigChooser(onNoSurfaceFormat))
        preserveEGLContextOnPause = true
        setRenderer(
            GlesRenderer(engine, clock, probeReadout) { failure ->
                onFailureChanged(failure)
                // One more frame, so a failure that happened mid-frame is on screen in the error colour at once.
                requestRender()
            }
        )
        renderMode = renderModeFor(engine.lab.mode)
    }

    /** Shows [mode]: switches the scene on the GL thread (which ends any gesture) and picks the render mode. */
    fun showMode(mode: Mode) {
        renderMode = renderModeFor(mode)
        onGl { engine.lab.select(mode) }
    }

    /** Sets [mode]'s workbench controls on the GL thread and redraws. */
    fun setControls(mode: Mode, controls: LightingControls) =
        onGl { engine.lab.scenes.getValue(mode).controls = controls }

    /** Turns the probe switch on or off on the GL thread (a one-pointer drag then probes instead of moving things). */
    fun setProbing(on: Boolean) = onGl { engine.lab.probing = on }

    /** Removes the current mode's probe on the GL thread. */
    fun clearProbe() = onGl { engine.lab.clearProbe() }

    /** Runs [change] on the GL thread, then publishes the snapshot and asks for a frame. */
    private fun onGl(change: () -> Unit) {
        queueEvent {
            change()
            latestSnapshot = engine.lab.snapshot()
        }
        requestRender()
    }

    /**
     * The assignment's touch handler. Each event becomes one [TouchSample] (the fingers down AFTER it and their
     * centroid) handed to the GL thread: ACTION_DOWN starts a gesture, ACTION_MOVE continues it, a second finger
     * (POINTER_DOWN) or one lifted (POINTER_UP) restarts it from where the fingers are, UP and CANCEL end it.
     */
    @SuppressLint("ClickableViewAccessibility")
    override fun onTouchEvent(event: MotionEvent): Boolean {
        when (event.actionMasked) {
            MotionEvent.ACTION_DOWN,
            MotionEvent.ACTION_MOVE,
            MotionEvent.ACTION_POINTER_DOWN,
            MotionEvent.ACTION_POINTER_UP,
            MotionEvent.ACTION_CANCEL -> send(TouchSample.of(event))

            MotionEvent.ACTION_UP -> {
                send(TouchSample.of(event))
                performClick()
            }

            else -> return false // hover, scroll, buttons: not gestures of this app
        }
        return true
    }

    /**
     * The app draws over [right] pixels at this view's right edge and [bottom] at its bottom (the edge strip and the
     * hint): the scenes' start views are framed in the rest, on the GL thread.
     */
    fun cover(right: Float, bottom: Float) = queueEvent {
        if (engine.lab.cover(right, bottom)) {
            latestSnapshot = engine.lab.snapshot()
            requestRender()
        }
    }

    private fun send(sample: TouchSample) = queueEvent {
        if (engine.lab.touch(sample.x, sample.y, sample.pointerCount, newGesture = sample.starts)) {
            latestSnapshot = engine.lab.snapshot()
            requestRender()
        }
    }

    override fun performClick(): Boolean = super.performClick()

    /** RENDERMODE_CONTINUOUSLY for animated scenes (Pyramid), RENDERMODE_WHEN_DIRTY for the rest. */
    private fun renderModeFor(mode: Mode): Int =
        if (engine.lab.scenes.getValue(mode).animates) RENDERMODE_CONTINUOUSLY else RENDERMODE_WHEN_DIRTY
}
