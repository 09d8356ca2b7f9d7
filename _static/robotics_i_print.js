// robotics_i workbook: before printing, open every folded solution and hint (<details> and the
// sphinx-togglebutton dropdowns), so that paper shows what the screen folds. Added to every page.
(function () {
  function unfold() {
    document.querySelectorAll("details").forEach(function (d) { d.setAttribute("open", ""); });
    document.querySelectorAll(".toggle-hidden").forEach(function (e) { e.classList.remove("toggle-hidden"); });
  }
  window.roboticsUnfold = unfold;
  window.addEventListener("beforeprint", unfold);
  if (window.matchMedia) {
    var mq = window.matchMedia("print");
    if (mq.addEventListener) { mq.addEventListener("change", function (e) { if (e.matches) unfold(); }); }
  }
})();
