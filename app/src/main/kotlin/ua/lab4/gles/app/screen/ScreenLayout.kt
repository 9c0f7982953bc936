package ua.lab4.gles.app.screen

import android.app.Activity
import android.os.Build
import android.util.TypedValue
import android.view.Gravity
import android.view.View
import android.view.WindowInsets
import android.widget.FrameLayout
import android.widget.LinearLayout
import android.widget.TextView
import android.widget.Toolbar
import kotlin.math.max

/**
 * The screen's frame: the [toolbar] (mode title, menu) over the [content] area, and the [hint] text view. Edge to
 * edge (enforced from Android 15 with targetSdk 35+): the window's insets become padding ([SafeArea]), so nothing
 * sits under the status bar, navigation bar or display cutout; the part of the right system-gesture inset beyond
 * that goes to the [StageLayout], which keeps its height control out of it. UI thread only.
 */
class ScreenLayout(private val activity: Activity) {
    /** The action bar: the mode's title and the menu. */
    val toolbar = Toolbar(activity).apply {
        setBackgroundColor(TOOLBAR_COLOR)
        setTitleTextColor(TITLE_COLOR)
    }

    /** The text over the scene: the mode's formula and gestures, or why nothing can be drawn. */
    val hint = TextView(activity).apply {
        setTextSize(TypedValue.COMPLEX_UNIT_SP, HINT_SP)
        setTextColor(HINT_TEXT_COLOR)
        setBackgroundColor(HINT_BACKGROUND)
        val pad = (HINT_PADDING_DP * resources.displayMetrics.density).toInt()
        setPadding(pad, pad, pad, pad)
    }

    /** The area under the toolbar. */
    val content = FrameLayout(activity)

    /** The whole screen, for setContentView. */
    val root = LinearLayout(activity).apply {
        orientation = LinearLayout.VERTICAL
        setBackgroundColor(BACKGROUND_COLOR)
        addView(toolbar, LinearLayout.LayoutParams(MATCH, WRAP))
        addView(content, LinearLayout.LayoutParams(MATCH, 0, 1f))
        setOnApplyWindowInsetsListener(::applyInsets)
    }

    /** The stage once [show]n (null on a device without OpenGL ES 3). */
    var stage: StageLayout? = null
        private set

    private var gestureRight = 0

    init {
        if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.R) activity.window.setDecorFitsSystemWindows(false)
    }

    /** Puts [stage] under the toolbar. */
    fun show(stage: StageLayout) {
        this.stage = stage
        stage.gestureRight = gestureRight
        content.addView(stage, FrameLayout.LayoutParams(MATCH, MATCH))
    }

    /** Shows only [message] in the hint, centred (no OpenGL ES 3 here). */
    fun showMessage(message: String) {
        hint.text = message
        hint.gravity = Gravity.CENTER
        content.addView(hint, FrameLayout.LayoutParams(MATCH, MATCH))
    }

    /** The status bar (and a top cutout) pads the toolbar, whose colour runs under it; the rest pads the screen. */
    private fun applyInsets(root: View, insets: WindowInsets): WindowInsets {
        val safe = SafeArea.of(insets)
        root.setPadding(safe.left, 0, safe.right, safe.bottom)
        toolbar.setPadding(0, safe.top, 0, 0)
        gestureRight = max(0, SafeArea.gestureRight(insets) - safe.right)
        stage?.gestureRight = gestureRight
        return if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.R) WindowInsets.CONSUMED else consumed(insets)
    }

    @Suppress("DEPRECATION") // API 28-29: WindowInsets.CONSUMED is API 30
    private fun consumed(insets: WindowInsets): WindowInsets = insets.consumeSystemWindowInsets()

    companion object {
        /** The hint's text size (sp)... */
        const val HINT_SP = 14f

        /** ...and while the workbench panel is open (StageLayout): smaller, so the panel and the scene keep room. */
        const val HINT_PANEL_SP = 12f
        private const val MATCH = FrameLayout.LayoutParams.MATCH_PARENT
        private const val WRAP = FrameLayout.LayoutParams.WRAP_CONTENT
        private const val HINT_PADDING_DP = 12f
        private const val HINT_TEXT_COLOR = 0xFFEEEEEE.toInt()
        private const val HINT_BACKGROUND = 0x99000000.toInt()
        private const val TOOLBAR_COLOR = 0xFF1E1E26.toInt()
        private const val TITLE_COLOR = 0xFFFFFFFF.toInt()
        private const val BACKGROUND_COLOR = 0xFF050508.toInt()
    }
}
