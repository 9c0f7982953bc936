package ua.lab4.gles.app

import android.annotation.SuppressLint
import android.content.Context
import android.opengl.GLSurfaceView
import android.view.MotionEvent
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.Mode

/**
 * The GL view: an OpenGL ES 3 context with a depth buffer, drawing [engine]. Thread contract: construct it and call
 * its methods on the UI thread; every touch and mode change reaches the engine on the GL thread through
 * [queueEvent], and [latestSnapshot] is published back from there. Renders continuously only while the current
 * scene animates (Pyramid); otherwise on demand, after each input that changed something.
 */
@SuppressLint("ViewConstructor")
class LabSurfaceView(
    context: Context,
    /** Owned by the GL thread once rendering starts. */
    val engine: LightingRenderer,
    clock: AnimationClock,
    onFailure: (String) -> Unit
) : GLSurfaceView(context) {
    /** The engine state after the last change, for onSaveInstanceState (written on the GL thread). */
    @Volatile
    var latestSnapshot: LabSnapshot = engine.lab.snapshot()
        private set

    init {
        setEGLContextClientVersion(3)
        setEGLConfigChooser(8, 8, 8, 8, DEPTH_BITS, 0)
        preserveEGLContextOnPause = true
        setRenderer(GlesRenderer(engine, clock, onFailure))
        renderMode = renderModeFor(engine.lab.mode)
    }

    /** Shows [mode]: switches the scene on the GL thread and picks the render mode. */
    fun showMode(mode: Mode) {
        renderMode = renderModeFor(mode)
        queueEvent {
            engine.lab.select(mode)
            latestSnapshot = engine.lab.snapshot()
        }
        requestRender()
    }

    @SuppressLint("ClickableViewAccessibility")
    override fun onTouchEvent(event: MotionEvent): Boolean {
        val sample = TouchSample.of(event)
        queueEvent {
            if (engine.lab.touch(sample.x, sample.y, sample.pointerCount)) {
                latestSnapshot = engine.lab.snapshot()
                requestRender()
            }
        }
        if (event.actionMasked == MotionEvent.ACTION_UP) performClick()
        return true
    }

    override fun performClick(): Boolean = super.performClick()

    /** RENDERMODE_CONTINUOUSLY for animated scenes (Pyramid), RENDERMODE_WHEN_DIRTY for the rest. */
    private fun renderModeFor(mode: Mode): Int =
        if (engine.lab.scenes.getValue(mode).animates) RENDERMODE_CONTINUOUSLY else RENDERMODE_WHEN_DIRTY

    private companion object {
        const val DEPTH_BITS = 16
    }
}
