package ua.lab4.gles.app

import android.opengl.GLSurfaceView
import javax.microedition.khronos.egl.EGLConfig
import javax.microedition.khronos.opengles.GL10
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.AnimationClock

/**
 * GLSurfaceView.Renderer that forwards to the engine's [LightingRenderer]. onSurfaceCreated runs on every new EGL
 * context (first start and after a context loss) and rebuilds all GL objects there. [onFailure] is called on the
 * GL thread whenever the engine's failure changes: with the message when the shaders cannot be built or a GL call
 * failed, with null when a new surface brought it back. Called by GLSurfaceView on its GL thread only.
 */
class GlesRenderer(
    val engine: LightingRenderer,
    private val clock: AnimationClock,
    private val onFailure: (String) -> Unit
) : GLSurfaceView.Renderer {
    override fun onSurfaceCreated(unused: GL10?, config: EGLConfig?) {
        engine.onSurfaceCreated()
        engine.failure?.let(onFailure)
    }

    override fun onSurfaceChanged(unused: GL10?, width: Int, height: Int) = engine.onSurfaceChanged(width, height)

    override fun onDrawFrame(unused: GL10?) = engine.drawFrame(clock.elapsedSeconds())
}
