package ua.lab4.gles.app

import android.view.MotionEvent
import android.view.View
import org.junit.Assert.assertTrue
import org.robolectric.Robolectric
import org.robolectric.Shadows.shadowOf
import ua.lab4.gles.R
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.app.workbench.WorkbenchPanel

/**
 * A started activity with the workbench panel open and laid out, the engine framed at the GL view's size, and one
 * stylus ([touches]): what the lights' tests drive. Robolectric's UI thread.
 */
internal class LightsBench(val activity: MainActivity) {
    val touches = Touches(MotionEvent.TOOL_TYPE_STYLUS)
    val view = activity.glView!!
    val lab = view.engine.lab
    val panel: WorkbenchPanel = activity.workbench!!.panel
    val row get() = panel.lightsRow

    fun count() = view.onGlThread { lab.scene.lightCount }

    fun selected() = view.onGlThread { lab.scene.selectedLight }

    /** One pointer down and up on [view] at [fraction] of its width, then what the GL thread posts back. */
    fun tap(view: View, fraction: Float = 0.5f) {
        assertTrue("$view is laid out", view.width > 0 && view.height > 0)
        val at = view.width * fraction to view.height / 2f
        view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, at))
        view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_UP, at))
        settle()
    }

    /** Lets the queued GL events run and what they post reach the UI. */
    fun settle() {
        Phones.idle()
        this.view.onGlThread { }
        Phones.idle()
    }
}

/** Runs [check] on a [LightsBench] in [mode] (a menu id; the start mode when null). */
internal fun onLightsBench(mode: Int? = null, check: LightsBench.() -> Unit) =
    Robolectric.buildActivity(MainActivity::class.java).setup().use { c ->
        val activity = c.get()
        mode?.let { shadowOf(activity).clickMenuItem(it) }
        shadowOf(activity).clickMenuItem(R.id.workbench)
        Phones.settle(activity)
        val bench = LightsBench(activity)
        bench.view.onGlThread { bench.lab.resize(bench.view.width, bench.view.height) }
        bench.check()
    }
