package ua.lab4.gles.app

import android.annotation.SuppressLint
import android.content.Context
import android.util.TypedValue
import android.view.Gravity
import android.widget.LinearLayout
import android.widget.SeekBar
import android.widget.TextView
import java.util.Locale
import ua.lab4.gles.R

/**
 * One workbench slider: "Ka 0.30" and a SeekBar on [scale]. [onValue] gets the value when the user moves the bar
 * (touch, stylus, mouse or keys), never when [show] sets it. UI thread only.
 */
@SuppressLint("ViewConstructor")
class SliderRow(context: Context, val scale: SliderScale, private val onValue: (Float) -> Unit) :
    LinearLayout(context) {
    private val label = TextView(context).apply {
        setTextColor(PanelStyle.TEXT)
        setTextSize(TypedValue.COMPLEX_UNIT_SP, PanelStyle.TEXT_SP)
        minWidth = PanelStyle.px(context, PanelStyle.LABEL_DP)
    }

    /** The bar (public for tests and accessibility). */
    val bar = SeekBar(context).apply {
        max = SliderScale.STEPS
        contentDescription = scale.symbol
        setOnSeekBarChangeListener(object : SeekBar.OnSeekBarChangeListener {
            override fun onProgressChanged(seekBar: SeekBar, progress: Int, fromUser: Boolean) {
                if (!fromUser) return
                val v = scale.toValue(progress)
                showLabel(v)
                onValue(v)
            }

            override fun onStartTrackingTouch(seekBar: SeekBar) = Unit

            override fun onStopTrackingTouch(seekBar: SeekBar) = Unit
        })
    }

    init {
        orientation = HORIZONTAL
        gravity = Gravity.CENTER_VERTICAL
        addView(label, LayoutParams(LayoutParams.WRAP_CONTENT, LayoutParams.WRAP_CONTENT))
        addView(bar, LayoutParams(0, PanelStyle.px(context, PanelStyle.ROW_DP), 1f))
    }

    /** Shows [value] without calling [onValue]. */
    fun show(value: Float) {
        showLabel(value)
        bar.progress = scale.toProgress(value)
    }

    private fun showLabel(value: Float) {
        val digits = when {
            scale.logarithmic && value >= 10f -> "%.0f"
            scale == SliderScale.INTENSITY -> "%.2f"
            scale.logarithmic -> "%.1f"
            else -> "%.2f"
        }
        label.text = context.getString(R.string.slider_value, scale.symbol, digits.format(Locale.ROOT, value))
    }
}
