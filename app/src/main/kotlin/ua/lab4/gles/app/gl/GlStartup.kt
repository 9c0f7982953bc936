package ua.lab4.gles.app.gl

import android.app.ActivityManager
import android.content.Context
import android.content.pm.ApplicationInfo
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.render.LightPoint
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LightingLab

/**
 * How the app starts its GL, once, on the UI thread: whether the device offers OpenGL ES 3 at all ([hasEs3]), and the
 * GL view over the engine ([createView]) with the GL backend of this build ([backend]).
 */
object GlStartup {
    /** OpenGL ES 3.0 as ConfigurationInfo.reqGlEsVersion writes it (major in the high 16 bits). */
    private const val GLES3_VERSION = 0x30000

    /**
     * Whether the device reports OpenGL ES 3.0 or newer, what the shaders need (the manifest's 3.2 keeps stores from
     * offering the app elsewhere, but a sideloaded APK can still land on an older GPU).
     */
    fun hasEs3(context: Context): Boolean {
        val manager = context.getSystemService(Context.ACTIVITY_SERVICE) as ActivityManager?
        return (manager?.deviceConfigurationInfo?.reqGlEsVersion ?: 0) >= GLES3_VERSION
    }

    /** The engine's [Gl] on GLES32: in a debuggable build wrapped in [CheckedGl] (a GL error throws at its call). */
    internal fun backend(context: Context): Gl = if (debuggable(context)) CheckedGl(AndroidGl()) else AndroidGl()

    /**
     * Whether this build is debuggable (the manifest's android:debuggable, set for the debug build only). The release
     * build's R8 rules assume false (proguard-rules.pro), so the checking GL is not in the release APK at all.
     */
    @JvmStatic
    fun debuggable(context: Context): Boolean = context.applicationInfo.flags and ApplicationInfo.FLAG_DEBUGGABLE != 0

    /**
     * The GL view drawing [lab] at [clock]'s time, with the [backend] and the light point sized for this screen's
     * density ([LightPoint]); it tells [events] what happens on the GL thread.
     */
    fun createView(context: Context, lab: LightingLab, clock: AnimationClock, events: GlEvents): LabSurfaceView {
        val pointPixels = LightPoint.pixels(context.resources.displayMetrics.density)
        val renderer = LightingRenderer(backend(context), lab, lightPointPixels = pointPixels)
        return LabSurfaceView(context, renderer, clock, events)
    }
}
