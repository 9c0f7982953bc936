package ua.lab4.gles.app.workbench

import android.content.Context
import android.widget.Button
import org.joml.Vector3fc

/** Sizes and colours of the workbench panel (dp and sp; ARGB), and the widgets its rows share. UI thread. */
object PanelStyle {
    const val TEXT = 0xFFEEEEEE.toInt()
    const val BACKGROUND = 0xE0101018.toInt()
    const val TEXT_SP = 14f
    const val LEGEND_SP = 12f

    /** Touch targets are at least 48 dp tall (Android's accessibility guideline). */
    const val ROW_DP = 48f
    const val SWATCH_DP = 48f
    const val PADDING_DP = 8f

    /** Width of a row's label ("Ka 0.30", "Light"), so the bars and swatches line up. */
    const val LABEL_DP = 76f

    /** [dp] in pixels on this screen. */
    fun px(context: Context, dp: Float): Int = (dp * context.resources.displayMetrics.density + 0.5f).toInt()

    /** A panel button: [text] as written (not capitalised), at least 48 dp tall, calling [onClick]. */
    fun button(context: Context, text: Int, onClick: () -> Unit): Button = Button(context).apply {
        setText(text)
        isAllCaps = false
        minHeight = px(context, ROW_DP)
        setOnClickListener { onClick() }
    }

    /** An opaque ARGB colour of [c] (channels clamped to 0-1). */
    fun argb(c: Vector3fc): Int {
        fun b(x: Float) = (x.coerceIn(0f, 1f) * 255f + 0.5f).toInt()
        return (0xFF shl 24) or (b(c.x()) shl 16) or (b(c.y()) shl 8) or b(c.z())
    }
}
