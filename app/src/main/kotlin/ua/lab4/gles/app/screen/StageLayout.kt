package ua.lab4.gles.app.screen

import android.annotation.SuppressLint
import android.content.Context
import android.content.res.Configuration
import android.graphics.Rect
import android.util.TypedValue
import android.view.View
import android.view.ViewGroup
import android.widget.ScrollView
import android.widget.TextView
import kotlin.math.max
import kotlin.math.min

/**
 * The area under the toolbar: the GL view filling it, and over it the height control at the right edge (clear of
 * the system-gesture insets, [gestureRight]), the hint (at most a third of the scene's height, scrolling beyond)
 * and the workbench [panel] when [panelOpen]. Every size comes from this view's own size, so it follows the window
 * (rotation, split screen, freeform resizes) without a recreate; "landscape" means wider than high.
 * Portrait: the hint over the panel at the bottom, full width; the panel takes [PANEL_PORTRAIT_SHARE] of the height
 * (at least [PANEL_MIN_DP] where that leaves the scene room). Landscape: with the panel open, a column left of the
 * height control ([PANEL_LANDSCAPE_SHARE] of the width) holds the hint over the panel; closed, the hint is at the
 * bottom. After a layout in which this view's size, the panel's state or the insets changed (never only the hint's
 * text), [onCover] gets what the overlays cover of the GL view (right, bottom; pixels), so the scenes' start views
 * are framed in the rest without jumping as the hint gains a line. [onShape] hears when landscape flips.
 * UI thread only.
 */
@SuppressLint("ViewConstructor")
class StageLayout(
    context: Context,
    private val glView: View,
    /** The height/pitch control. */
    val heightControl: View,
    /** The hint's text view (this layout wraps it in a scroller and sets its size). */
    hint: TextView,
    private val panel: View,
    private val onCover: (right: Float, bottom: Float) -> Unit,
    private val onShape: () -> Unit
) : ViewGroup(context) {
    private val density = resources.displayMetrics.density
    private val hintText = hint

    /** The hint's visible box: scrolls when the text is taller than a third of the scene. */
    val hintBox = ScrollView(context).apply {
        isVerticalScrollBarEnabled = true
        addView(hint)
    }

    /** Whether the workbench panel is shown. */
    var panelOpen = false
        set(value) {
            field = value
            panel.visibility = if (value) VISIBLE else GONE
            val size = if (value) ScreenLayout.HINT_PANEL_SP else ScreenLayout.HINT_SP
            hintText.setTextSize(TypedValue.COMPLEX_UNIT_SP, size)
            requestLayout()
        }

    /** Pixels at the right edge that belong to the system's back gesture (beyond the padding already kept clear). */
    var gestureRight = 0
        set(value) {
            if (value == field) return
            field = value
            requestLayout()
        }

    /** Wider than high (at the last layout; before the first, the configuration's orientation). */
    var landscape = resources.configuration.orientation == Configuration.ORIENTATION_LANDSCAPE
        private set

    private val controlRect = Rect()
    private val hintRect = Rect()
    private val panelRect = Rect()
    private var coverRight = 0f
    private var coverBottom = 0f
    private var fitted: List<Any>? = null

    init {
        addView(glView)
        addView(hintBox)
        addView(panel)
        addView(heightControl)
        panel.visibility = GONE
        hintText.setTextSize(TypedValue.COMPLEX_UNIT_SP, ScreenLayout.HINT_SP)
    }

    private fun dp(v: Float) = (v * density + 0.5f).toInt()

    override fun onMeasure(widthMeasureSpec: Int, heightMeasureSpec: Int) {
        val w = MeasureSpec.getSize(widthMeasureSpec)
        val h = MeasureSpec.getSize(heightMeasureSpec)
        setMeasuredDimension(w, h)
        glView.measure(exactly(w), exactly(h))
        val wide = w > h
        val gap = dp(GAP_DP)
        val controlWidth = dp(HeightControl.WIDTH_DP)
        val controlRight = w - gestureRight - gap
        val foot = w - controlRight + controlWidth
        var regionTop = 0
        var regionBottom = h
        if (wide && panelOpen) {
            val column = max((w * PANEL_LANDSCAPE_SHARE).toInt(), min(dp(PANEL_MIN_DP), (w - foot) / 2))
            val right = w - foot
            val hintHeight = measureHint(column, h / 3)
            hintRect.set(right - column, 0, right, hintHeight)
            panelRect.set(right - column, hintHeight, right, h)
            coverRight = (foot + column).toFloat()
            coverBottom = 0f
        } else if (wide) {
            val hintHeight = measureHint(w - foot, h / 3)
            hintRect.set(0, h - hintHeight, w - foot, h)
            panelRect.setEmpty()
            coverRight = foot.toFloat()
            coverBottom = hintHeight.toFloat()
        } else {
            val panelHeight = if (panelOpen) {
                max((h * PANEL_PORTRAIT_SHARE).toInt(), min(dp(PANEL_MIN_DP), (h * PANEL_PORTRAIT_MAX).toInt()))
            } else {
                0
            }
            val hintHeight = measureHint(w, (h - panelHeight) / 3)
            panelRect.set(0, h - panelHeight, w, h)
            hintRect.set(0, h - panelHeight - hintHeight, w, h - panelHeight)
            coverRight = foot.toFloat()
            coverBottom = (panelHeight + hintHeight).toFloat()
            regionBottom = hintRect.top
        }
        if (panelOpen) panel.measure(exactly(panelRect.width()), exactly(panelRect.height()))
        val margin = dp(GAP_DP * 2)
        val controlHeight = min(dp(HeightControl.MAX_HEIGHT_DP), regionBottom - regionTop - 2 * margin)
            .coerceAtLeast(0)
        val controlTop = regionTop + (regionBottom - regionTop - controlHeight) / 2
        controlRect.set(controlRight - controlWidth, controlTop, controlRight, controlTop + controlHeight)
        heightControl.measure(exactly(controlRect.width()), exactly(controlRect.height()))
    }

    /** Measures the hint [width] wide and at most [maxHeight] high; returns its height. */
    private fun measureHint(width: Int, maxHeight: Int): Int {
        hintBox.measure(exactly(width), MeasureSpec.makeMeasureSpec(maxHeight.coerceAtLeast(0), MeasureSpec.AT_MOST))
        return hintBox.measuredHeight
    }

    override fun onLayout(changed: Boolean, l: Int, t: Int, r: Int, b: Int) {
        glView.layout(0, 0, r - l, b - t)
        hintBox.layout(hintRect.left, hintRect.top, hintRect.right, hintRect.bottom)
        if (panelOpen) panel.layout(panelRect.left, panelRect.top, panelRect.right, panelRect.bottom)
        heightControl.layout(controlRect.left, controlRect.top, controlRect.right, controlRect.bottom)
        val wide = r - l > b - t
        val key = listOf(r - l, b - t, panelOpen, gestureRight)
        if (key != fitted) {
            fitted = key
            onCover(coverRight, coverBottom)
        }
        if (wide != landscape) {
            landscape = wide
            post { onShape() }
        }
    }

    private fun exactly(size: Int) = MeasureSpec.makeMeasureSpec(size.coerceAtLeast(0), MeasureSpec.EXACTLY)

    private companion object {
        /** The panel's share of the stage's height in portrait... */
        const val PANEL_PORTRAIT_SHARE = 0.3f

        /** ...and at most this share where [PANEL_MIN_DP] asks for more. */
        const val PANEL_PORTRAIT_MAX = 0.35f

        /** The panel's column: this share of the stage's width in landscape. */
        const val PANEL_LANDSCAPE_SHARE = 0.42f

        /** The panel's usable minimum (height in portrait, width in landscape) where the scene keeps enough. */
        const val PANEL_MIN_DP = 160f

        /**
         * Air between the height control and the right edge or the back gesture's zone (twice this above and below).
         */
        const val GAP_DP = 4f
    }
}
